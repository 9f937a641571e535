# The Python module `sparsedg` (pybind11): BUILD/python/sparsedg/ holds the package, its
# __init__.py and the compiled _sparsedg, so `PYTHONPATH=BUILD/python python3 -c "import sparsedg"`
# works from the build folder; installed into Debian's python3 module folder (and the .deb).
# Built for the system's python3 (/usr/bin/python3 when it exists: the interpreter Debian's NumPy
# and Blender use; -DPython3_EXECUTABLE=... for another).
if(SPARSEDG_SANITIZE)
  # A sanitized extension cannot load into an unsanitized interpreter.
  message(STATUS "Python module: not built with the sanitizers")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.7 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(WARNING "Python module: skipped (needs python3-dev and pybind11-dev; ./setup.sh installs them)")
  return()
endif()
message(STATUS "Python module: for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

set(SPARSEDG_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "The build's Python folder (PYTHONPATH)")
set(SPARSEDG_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "The interpreter the module is built for")
set(SPARSEDG_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the package, under the prefix (Debian's python3 module folder)")

file(GLOB PYTHON_MODULE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation (nor strip; CPack strips): the core's code, inline
# templates included, is the same as the CLI's (docs/python.md, "Overhead against the CLI").
pybind11_add_module(sparsedg_python MODULE NO_EXTRAS ${PYTHON_MODULE_SOURCES})
target_link_libraries(sparsedg_python PRIVATE sparsedg sparsedg_warnings)
set_target_properties(sparsedg_python PROPERTIES OUTPUT_NAME _sparsedg
                      LIBRARY_OUTPUT_DIRECTORY ${SPARSEDG_PYTHON_DIR}/sparsedg)
# The package's Python files next to the extension.
file(GLOB PYTHON_PACKAGE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sparsedg/*.py)
foreach(file ${PYTHON_PACKAGE_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${SPARSEDG_PYTHON_DIR}/sparsedg/${name} COPYONLY)
endforeach()

install(TARGETS sparsedg_python LIBRARY DESTINATION ${SPARSEDG_PYTHON_INSTALL_DIR}/sparsedg)
install(FILES ${PYTHON_PACKAGE_FILES} DESTINATION ${SPARSEDG_PYTHON_INSTALL_DIR}/sparsedg)
