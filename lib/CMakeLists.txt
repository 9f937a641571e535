# The core library: Eigen, OpenMesh and (serial) HDF5 only. No Qt, no VTK.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 REQUIRED COMPONENTS C)
find_path(OPENMESH_INCLUDE_DIR OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh REQUIRED)
find_library(OPENMESH_CORE_LIBRARY NAMES OpenMeshCore REQUIRED)

# Sources by layer, public headers mirror them (lib/include/sparsedg/<layer>/, lib/src/<layer>/).
# The layer order, lowest first, is written here only: a layer includes the layers before it and
# its own, never one after it. tests/architecture/check_architecture.py checks it (CTest
# "architecture: ..."), and tests/ mirrors the same folders. io reads and writes what the others
# make; src/io/assimp is a target of its own (below).
set(SPARSEDG_LAYERS core geometry solver representation decompose pose fit evaluation pipeline io
    CACHE INTERNAL "the core library's layers, lowest first")
file(GLOB_RECURSE SPARSEDG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER SPARSEDG_SOURCES EXCLUDE REGEX "/src/io/assimp/")
add_library(sparsedg STATIC ${SPARSEDG_SOURCES})
add_library(SparseDG::sparsedg ALIAS sparsedg)
set_target_properties(sparsedg PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(sparsedg PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Third-party headers are SYSTEM so that their warnings do not count as ours.
target_include_directories(sparsedg SYSTEM PRIVATE ${OPENMESH_INCLUDE_DIR} ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(sparsedg PRIVATE _USE_MATH_DEFINES ${HDF5_C_DEFINITIONS})
# Eigen's own OpenMP threading of matrix products blocks the inner dimension differently with one
# thread than with several, so results changed with the thread count (issue 30, item 5); the
# library threads its big products itself (solver/kernels.inl: fixed panels of output columns).
# PUBLIC: every translation unit that instantiates Eigen's products must see the same setting.
target_compile_definitions(sparsedg PUBLIC EIGEN_DONT_PARALLELIZE)
target_link_libraries(sparsedg
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE ${OPENMESH_CORE_LIBRARY} ${HDF5_C_LIBRARIES} $<BUILD_INTERFACE:sparsedg_warnings>)

# The Assimp importer (io/assimp_importer.h): only these sources include Assimp; their objects
# join the library, which links Assimp privately.
find_package(assimp 5.2 REQUIRED)
file(GLOB SPARSEDG_ASSIMP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/assimp/*.cpp)
add_library(sparsedg_assimp OBJECT ${SPARSEDG_ASSIMP_SOURCES})
set_target_properties(sparsedg_assimp PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(sparsedg_assimp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
# zlib: the FBX check (src/io/assimp/fbx_check.h) inflates animation curves before Assimp reads them.
find_package(ZLIB REQUIRED)
target_compile_definitions(sparsedg_assimp PRIVATE EIGEN_DONT_PARALLELIZE)
target_link_libraries(sparsedg_assimp PRIVATE Eigen3::Eigen assimp::assimp ZLIB::ZLIB sparsedg_warnings)
target_sources(sparsedg PRIVATE $<TARGET_OBJECTS:sparsedg_assimp>)
target_link_libraries(sparsedg PRIVATE assimp::assimp ZLIB::ZLIB)

install(TARGETS sparsedg EXPORT SparseDGTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/sparsedg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(NOT SPARSEDG_FUZZ)  # the fuzz build (tests/fuzz) needs only the core
  add_subdirectory(gltf)
endif()
