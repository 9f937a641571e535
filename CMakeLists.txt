cmake_minimum_required(VERSION 3.22)
# C is enabled because Debian's VTK package refers to MPI::MPI_C (docs/qt6-vtk.md).
project(SparseDG VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Sparse localized decomposition of deformation gradients")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPARSEDG_BUILD_STUDIO "Build the Qt6/VTK desktop application" ON)
option(SPARSEDG_BUILD_TESTS "Build the Catch2 test suite" ON)
option(SPARSEDG_BUILD_PYTHON "Build the Python module sparsedg (python/; skipped without pybind11)" ON)
option(SPARSEDG_WERROR "Treat warnings as errors" OFF)
option(SPARSEDG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The libFuzzer targets (tests/fuzz; clang only): the core library with ASan + UBSan and the
# fuzzer's coverage instrumentation, and the fuzz targets; no applications, tests or glTF writer.
# tests/fuzz/run_fuzz.sh configures and runs such a build.
option(SPARSEDG_FUZZ "Build the libFuzzer targets of tests/fuzz (clang) instead of the applications and tests" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_library(sparsedg_warnings INTERFACE)
target_compile_options(sparsedg_warnings INTERFACE -Wall -Wextra $<$<BOOL:${SPARSEDG_WERROR}>:-Werror>)
if(SPARSEDG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SPARSEDG_FUZZ)
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
enable_testing()

add_subdirectory(lib)
if(SPARSEDG_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  if(SPARSEDG_BUILD_PYTHON)
    add_subdirectory(python)  # before app/: the Blender add-on (app/blender) bundles the module
  endif()
  add_subdirectory(app)
  add_subdirectory(packaging)
  if(SPARSEDG_BUILD_TESTS)
    add_subdirectory(tests)
  endif()
endif()

message(STATUS "SparseDG ${PROJECT_VERSION}: build type ${CMAKE_BUILD_TYPE}, studio ${SPARSEDG_BUILD_STUDIO}, "
               "tests ${SPARSEDG_BUILD_TESTS}, python ${SPARSEDG_BUILD_PYTHON}, sanitizers ${SPARSEDG_SANITIZE}, "
               "fuzz targets ${SPARSEDG_FUZZ}, ccache ${CCACHE_PROGRAM}")
