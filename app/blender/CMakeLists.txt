# The Blender add-on (sparsedg_blender/) as the zip that Blender's Preferences > Add-ons >
# Install... takes: BUILD/blender/sparsedg_blender.zip bundles the build's Python module inside
# the add-on's folder (module_loader.py finds it there); the installed zip
# (share/sparsedg/blender/, in the .deb too) holds the add-on only, and Blender finds the
# installed module on its sys.path (Debian's Blender runs the system python3).
file(GLOB ADDON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sparsedg_blender/*.py)
file(GLOB PYTHON_PACKAGE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/sparsedg/*.py)
set(SPARSEDG_BLENDER_ADDON_ZIP ${CMAKE_BINARY_DIR}/blender/sparsedg_blender.zip CACHE INTERNAL
    "The add-on zip with the module bundled (tests/blender installs it)")
set(addon_only_zip ${CMAKE_CURRENT_BINARY_DIR}/install/sparsedg_blender.zip)
set(stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
add_custom_command(
  OUTPUT ${SPARSEDG_BLENDER_ADDON_ZIP} ${addon_only_zip}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/addon/sparsedg_blender ${stage}/bundle/sparsedg_blender/sparsedg
          ${CMAKE_BINARY_DIR}/blender ${CMAKE_CURRENT_BINARY_DIR}/install
  COMMAND ${CMAKE_COMMAND} -E copy ${ADDON_FILES} ${stage}/addon/sparsedg_blender/
  COMMAND ${CMAKE_COMMAND} -E copy ${ADDON_FILES} ${stage}/bundle/sparsedg_blender/
  COMMAND ${CMAKE_COMMAND} -E copy ${PYTHON_PACKAGE_FILES} $<TARGET_FILE:sparsedg_python> ${stage}/bundle/sparsedg_blender/sparsedg/
  COMMAND ${CMAKE_COMMAND} -E chdir ${stage}/addon ${CMAKE_COMMAND} -E tar cf ${addon_only_zip} --format=zip sparsedg_blender
  COMMAND ${CMAKE_COMMAND} -E chdir ${stage}/bundle ${CMAKE_COMMAND} -E tar cf ${SPARSEDG_BLENDER_ADDON_ZIP} --format=zip sparsedg_blender
  DEPENDS ${ADDON_FILES} ${PYTHON_PACKAGE_FILES} sparsedg_python
  COMMENT "The Blender add-on zip (blender/sparsedg_blender.zip)")
add_custom_target(sparsedg_blender_addon ALL DEPENDS ${SPARSEDG_BLENDER_ADDON_ZIP} ${addon_only_zip})
install(FILES ${addon_only_zip} DESTINATION ${CMAKE_INSTALL_DATADIR}/sparsedg/blender)
