# glTF 2.0 export (tinygltf, Debian's shared build): its own library so that the core does not
# depend on tinygltf. The CLI and the studio link it.
find_package(TinyGLTF 2.7 REQUIRED CONFIG)
add_library(sparsedg_gltf STATIC src/gltf_export.cpp)
target_include_directories(sparsedg_gltf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(sparsedg_gltf PRIVATE SPARSEDG_GLTF_VERSION="${PROJECT_VERSION}")
target_link_libraries(sparsedg_gltf PUBLIC sparsedg PRIVATE TinyGLTF::TinyGLTF sparsedg_warnings)
