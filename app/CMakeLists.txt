add_subdirectory(cli)
if(SPARSEDG_BUILD_STUDIO)
  add_subdirectory(studio)
endif()
