cmake_minimum_required(VERSION 3.20)
project(hic-sim VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Scenario simulator for hybrid impedance control of robot manipulators")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HIC_SIM_BUILD_TESTS "Build the GoogleTest suites and CLI tests" ON)
option(HIC_SIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(HIC_SIM_WERROR "Treat warnings in hic-sim's own code as errors" OFF)
option(HIC_SIM_FUZZ "Build the libFuzzer harnesses tests/fuzz/fuzz_* (clang only; scripts/fuzz.sh)"
       OFF)
# The Python module (python/, docs/python.md) links the static layer libraries into a shared
# object, and installed libraries may end up in a consumer's shared library: build them as PIC.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.0 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(valijson REQUIRED)
find_package(muparser REQUIRED)
# Header-only (fmt::fmt-header-only): Dragonbox for the trace's numbers, no run-time library.
find_package(fmt 9 REQUIRED)
# Serial chains from URDF (src/model/urdf_chain.h): urdfdom parses, Orocos KDL does the dynamics.
# Debian's orocos_kdl config defines no imported target, only orocos_kdl_LIBRARIES.
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
# The design tool's bounded optimiser for more than two free parameters (docs/design.md).
find_package(NLopt 2.7 REQUIRED)

# Warnings apply to our targets only (not to global flags): see hic_warnings.
add_library(hic_warnings INTERFACE)
target_compile_options(hic_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${HIC_SIM_WERROR}>:-Werror>)
# GCC 12 reports -Wrestrict inside libstdc++'s std::string concatenation at -O2/-O3, a known
# false positive (GCC bug 105651, fixed in GCC 13); it says nothing about our code.
target_compile_options(hic_warnings INTERFACE
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)

# The fuzz build instruments every target for libFuzzer's coverage and runs ASan + UBSan
# (a UBSan report aborts, so the fuzzer sees it); only the harnesses link libFuzzer itself.
# Line tables only: all the reports use (scripts/sanitized-build.sh says what -g cost).
if(HIC_SIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HIC_SIM_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
include(cmake/HicSimPython.cmake)     # the `hicsim` module (option HIC_SIM_PYTHON)
include(cmake/HicSimPackaging.cmake)  # cmake --install, hicsimConfig.cmake, cpack -G DEB

if(HIC_SIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(Threads REQUIRED)
  add_subdirectory(tests)
elseif(HIC_SIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(HIC_SIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
