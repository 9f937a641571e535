# Desktop integration (one reverse-DNS id everywhere), the exported CMake package, and CPack.
set(SPARSEDG_APP_ID io.github.sparsedg.Studio)

if(SPARSEDG_BUILD_STUDIO)
  install(FILES ${SPARSEDG_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${SPARSEDG_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES icons/${SPARSEDG_APP_ID}.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  foreach(size 16 32 48 64 128 256)
    install(FILES icons/${SPARSEDG_APP_ID}-${size}.png
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
            RENAME ${SPARSEDG_APP_ID}.png)
  endforeach()
endif()

# find_package(SparseDG) for other C++ projects.
include(CMakePackageConfigHelpers)
set(SPARSEDG_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/SparseDG)
install(EXPORT SparseDGTargets NAMESPACE SparseDG:: DESTINATION ${SPARSEDG_CMAKE_DIR})
configure_package_config_file(SparseDGConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/SparseDGConfig.cmake
                              INSTALL_DESTINATION ${SPARSEDG_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/SparseDGConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/SparseDGConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/SparseDGConfigVersion.cmake
        DESTINATION ${SPARSEDG_CMAKE_DIR})

# A Debian package: `cpack -G DEB` in the build folder; dependencies from dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME sparsedg)
set(CPACK_PACKAGE_VENDOR "The SparseDG developers")
set(CPACK_PACKAGE_CONTACT "The SparseDG developers <sparsedg@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Sparse localized decomposition of mesh animations (library, CLI, studio, Python module)")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://github.com/sparsedg/sparsedg")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Python module (python/) is built for the system's python3 and imports NumPy; the Blender
# add-on runs in Debian's Blender, which uses that python3.
if(TARGET sparsedg_python)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-numpy")
  set(CPACK_DEBIAN_PACKAGE_SUGGESTS "blender")
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
include(CPack)
