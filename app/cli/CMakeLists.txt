file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
add_executable(sparsedg_cli ${CLI_SOURCES})
set_target_properties(sparsedg_cli PROPERTIES OUTPUT_NAME sparsedg RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(sparsedg_cli PRIVATE sparsedg sparsedg_gltf sparsedg_warnings)
target_include_directories(sparsedg_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
install(TARGETS sparsedg_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The repository's data sets (data/NAME/NAME.h5), the default of `sparsedg bench --data NAME`.
# Paths of the checkout are defined for the one file that reads them: a definition that names the
# checkout makes ccache miss from a clone elsewhere, on every file it is given to.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/command_bench.cpp PROPERTIES
  COMPILE_DEFINITIONS SPARSEDG_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
