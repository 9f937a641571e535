# The Python module's tests (pytest, Debian's python3-pytest): one CTest test per test file, run
# by the build's interpreter with the build's package first on PYTHONPATH; they compare with the
# build's command-line tool (SPARSEDG_CLI) and read data/ (SPARSEDG_SOURCE_DIR).
if(NOT TARGET sparsedg_python)
  return()
endif()
execute_process(COMMAND ${SPARSEDG_PYTHON_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(WARNING "pytest not found for ${SPARSEDG_PYTHON_EXECUTABLE}: the Python tests are not registered (./setup.sh installs python3-pytest)")
  return()
endif()
file(GLOB PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test ${PYTHON_TESTS})
  get_filename_component(name ${test} NAME)
  # -p no:cacheprovider: nothing written into the checkout; a scratch folder of its own per test
  # file (pytest empties it first), so that tests running at once (ctest -j) never share one.
  add_test(NAME "python: ${name}"
           COMMAND ${SPARSEDG_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/scratch-${name} ${test})
  set_tests_properties("python: ${name}" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${SPARSEDG_PYTHON_DIR};SPARSEDG_CLI=$<TARGET_FILE:sparsedg_cli>;SPARSEDG_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600 LABELS "python;fast")
endforeach()
