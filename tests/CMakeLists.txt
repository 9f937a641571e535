# One Catch2 executable per test file, in folders that mirror the core library's layers
# (tests/<layer>/test_<concept>.cpp; tests/cli for the command-line tool), registered with CTest.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

# Tests read HDF5 files directly (the library links it privately).
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 REQUIRED COMPONENTS C)

# Catch2's main, the helpers in support.h and the planted creature (creature.h), compiled once for all test executables.
add_library(sparsedg_test_support STATIC catch_main.cpp support.cpp creature.cpp)
target_link_libraries(sparsedg_test_support PUBLIC sparsedg Catch2::Catch2 ${HDF5_C_LIBRARIES} PRIVATE sparsedg_warnings)
target_include_directories(sparsedg_test_support SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(sparsedg_test_support PRIVATE
  SPARSEDG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPARSEDG_CLI="$<TARGET_FILE:sparsedg_cli>")
add_dependencies(sparsedg_test_support sparsedg_cli)

# The sanitizer build (SPARSEDG_SANITIZE, `./setup.sh test`'s third step) holds the tests of the
# layers that read input and run the kernels (core, io, geometry, solver, and the CLI, whose tests
# run the sanitized command on whole decompositions), plus the settings table and the pose library:
# compiling every test at -O1 with ASan costs more of CI's 30 minutes than it finds.
set(TEST_SOURCES)
if(SPARSEDG_SANITIZE)
  set(test_layers core io geometry solver cli)
  list(APPEND TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/decompose/test_settings_schema.cpp)
else()
  set(test_layers ${SPARSEDG_LAYERS} cli)
endif()
foreach(layer ${test_layers})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_*.cpp)
  list(APPEND TEST_SOURCES ${layer_sources})
endforeach()
# Labels: a test case tagged [slow] (minutes under the sanitizers, README "Continuous
# integration") is labelled "slow", every other one "fast"; the sanitizer build of `./setup.sh
# test` runs `ctest -L fast`. Tag a new test case [slow] when it takes more than ~5 s in Release
# on an idle machine; a slow one may take 1800 s (a loaded machine multiplies times by 5 to 10).
# (~[.]: the exclusion alone would also list the hidden test cases, [.benchmark] and the like.)
# Every ctest test runs one Catch test case by name, and ctest splits names at ';': a test case
# whose name held one matched nothing and passed. `--warn NoTests` makes a run that matches
# nothing fail (exit code 2).
set(catch_args --warn NoTests)
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sparsedg_test_support sparsedg_warnings)
  # Tests of a layer's internal headers (the HDF5 wrapper, the Assimp pre-checks) name them by
  # their path under lib/src: "io/hdf5/hdf5_file.h".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
  catch_discover_tests(${name} TEST_SPEC "~[slow]~[.]" TEST_PREFIX "${name}: " EXTRA_ARGS ${catch_args} PROPERTIES TIMEOUT 600 LABELS fast)
  file(STRINGS ${src} slow_cases REGEX "\\[slow\\]")
  if(slow_cases)
    catch_discover_tests(${name} TEST_SPEC "[slow]" TEST_PREFIX "${name}: " EXTRA_ARGS ${catch_args} PROPERTIES TIMEOUT 1800 LABELS slow)
  endif()
endforeach()

# Resources that only one test at a time may use: a test that needs one names it in its
# RESOURCE_LOCK property, and CTest never runs two such tests at once (with `ctest -j`).
#   display  the X display the GUI tests share when ctest runs inside one xvfb-run (tests/gui)
#   blender  a Blender process (a headless Blender is memory-hungry and writes to its user
#            folders); every test that starts Blender sets
#            set_tests_properties(<test> PROPERTIES RESOURCE_LOCK blender)

if(SPARSEDG_BUILD_STUDIO)
  add_subdirectory(gui)
endif()

# Import of Blender-made FBX, glTF and Collada files, checked against Blender's own frames
# (not in the sanitizer build, which runs the fast label only).
if(NOT SPARSEDG_SANITIZE)
  add_subdirectory(blender)
endif()

# The Python module (python/): pytest files, run with the build's package (tests/python).
add_subdirectory(python)

# The layout's own checks (issue 29): includes go down the layer order and form no circle, every
# path named in a comment or a document exists, every lib source has its test file, no source
# over 700 lines.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(architecture_check ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_architecture.py)
add_test(NAME "architecture: includes follow the layer order, no include circle"
         COMMAND Python3::Interpreter ${architecture_check} layers ${PROJECT_SOURCE_DIR} ${SPARSEDG_LAYERS})
add_test(NAME "architecture: every path named in a comment or a document exists"
         COMMAND Python3::Interpreter ${architecture_check} paths ${PROJECT_SOURCE_DIR})
add_test(NAME "architecture: every lib source has its test file"
         COMMAND Python3::Interpreter ${architecture_check} tests ${PROJECT_SOURCE_DIR})
add_test(NAME "architecture: no source over 700 lines"
         COMMAND Python3::Interpreter ${architecture_check} lengths ${PROJECT_SOURCE_DIR})
set_tests_properties("architecture: includes follow the layer order, no include circle"
                     "architecture: every path named in a comment or a document exists"
                     "architecture: every lib source has its test file"
                     "architecture: no source over 700 lines" PROPERTIES LABELS fast)

# Packaging: validators, install + find_package consumer, the .deb (scripts in tests/packaging).
add_test(NAME "packaging: desktop file, metainfo and icons validate"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_desktop_files.sh ${PROJECT_SOURCE_DIR})
add_test(NAME "packaging: install and find_package(SparseDG) from a consumer"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_install.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME "packaging: the .deb has its control fields and files"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_deb.sh ${CMAKE_BINARY_DIR}
                 $<$<BOOL:${SPARSEDG_BUILD_STUDIO}>:studio>)
set_tests_properties("packaging: install and find_package(SparseDG) from a consumer"
                     "packaging: the .deb has its control fields and files" PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)

# glTF export (lib/gltf) and its consumers: the Khronos validator (tests/gltf/validator, installed
# by ./setup.sh with npm ci) and Blender (one at a time: RESOURCE_LOCK blender).
if(NOT SPARSEDG_SANITIZE)  # unlabelled: the sanitizer build runs the fast label only
find_package(TinyGLTF 2.7 REQUIRED CONFIG)
add_library(sparsedg_gltf_test_support STATIC gltf/gltf_consumers.cpp)
target_link_libraries(sparsedg_gltf_test_support PUBLIC sparsedg_test_support PRIVATE sparsedg_warnings)
file(GLOB GLTF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gltf/test_*.cpp)
foreach(src ${GLTF_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sparsedg_gltf_test_support sparsedg_gltf TinyGLTF::TinyGLTF sparsedg_warnings)
  target_compile_definitions(${name} PRIVATE SPARSEDG_GLTF_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/gltf"
                                             SPARSEDG_GUI_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/gui")
  set(lock)
  if(name MATCHES "blender")
    set(lock RESOURCE_LOCK blender)
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS ${catch_args} PROPERTIES TIMEOUT 600 ${lock})
endforeach()
endif()

# Documentation: every relative link and image of every tracked Markdown file resolves, #anchors
# included (scripts/check_links.py; python3, standard library only). Labelled fast, so the
# sanitizer build's `ctest -L fast` runs it too (it takes well under a second).
add_test(NAME "docs: links resolve"
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_links.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("docs: links resolve" PROPERTIES LABELS fast TIMEOUT 60)
