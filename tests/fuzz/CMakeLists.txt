# The libFuzzer targets (SPARSEDG_FUZZ, clang): each links the core library, built with ASan +
# UBSan and the fuzzer's instrumentation (the top-level CMakeLists.txt). tests/fuzz/run_fuzz.sh
# configures this build, runs every target on a copy of its seed corpus (corpus/<target>) for its
# share of the time, and replays the damaged scenes of damage_scenes.py.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPARSEDG_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()

foreach(target frame_parser scene_import result_file handles_file)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE sparsedg)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The studio's session file is parsed with Qt's JSON (QtCore only): that target is built where Qt 6
# is found. Its sources are found by name under app/studio, wherever the studio keeps them; the
# studio's includes name their folder from app/studio (session/session_file.h).
find_package(Qt6 6.2 QUIET COMPONENTS Core)
file(GLOB_RECURSE SESSION_FILE_SOURCE ${PROJECT_SOURCE_DIR}/app/studio/session_file.cpp)
file(GLOB_RECURSE SESSION_FILE_HEADERS ${PROJECT_SOURCE_DIR}/app/studio/session_file.h ${PROJECT_SOURCE_DIR}/app/studio/pinned_handle.h)
if(Qt6Core_FOUND AND SESSION_FILE_SOURCE)
  set(session_include_dirs ${PROJECT_SOURCE_DIR}/app/studio)
  foreach(header ${SESSION_FILE_HEADERS})
    get_filename_component(dir ${header} DIRECTORY)
    list(APPEND session_include_dirs ${dir})
  endforeach()
  add_executable(fuzz_session_file fuzz_session_file.cpp ${SESSION_FILE_SOURCE})
  target_include_directories(fuzz_session_file PRIVATE ${session_include_dirs})
  target_link_libraries(fuzz_session_file PRIVATE sparsedg Qt6::Core)
  target_link_options(fuzz_session_file PRIVATE -fsanitize=fuzzer)
else()
  message(STATUS "fuzz: Qt 6 Core not found, no session-file fuzz target")
endif()
