# A program that embeds the simulator through the installed package (docs/library.md).
cmake_minimum_required(VERSION 3.20)
project(hicsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(hicsim 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hicsim::hicsim)
# Where the installed scenarios are: the package says so.
target_compile_definitions(consumer PRIVATE HICSIM_DATA_DIR="${hicsim_DATA_DIR}")
