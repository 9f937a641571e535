# A separate project that uses an installed SparseDG through find_package.
cmake_minimum_required(VERSION 3.22)
project(SparseDGConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(SparseDG 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE SparseDG::sparsedg)
