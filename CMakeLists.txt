cmake_minimum_required(VERSION 3.16)
project(fingerprint_topo_slam VERSION 0.1.0 LANGUAGES CXX)

# Fingerprint-based topological localization and mapping (Tapus, Tomatis & Siegwart, ISER 2004).
# One build for the library (libfp), the command-line tools (apps/), the tests and benchmarks.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FP_BUILD_TESTS "Build the GoogleTest unit tests and ctest regressions" ON)
option(FP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FP_BUILD_APPS "Build the command-line tools" ON)
option(FP_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FP_WERROR "Treat warnings as errors" OFF)
option(FP_FUZZ "Build only the libFuzzer harnesses of the parsers (clang; scripts/fuzz)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(FP_WERROR)
  add_compile_options(-Werror)
endif()
if(FP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FP_FUZZ needs clang (libFuzzer): CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FP_SANITIZE)
  set(FP_SANITIZERS address,undefined)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # A double out of an integer's range cast to it (map_io.cpp's rooms=1e300 was one): part of
    # clang's undefined, named so that it stays on; GCC's undefined does not include it.
    string(APPEND FP_SANITIZERS ",float-cast-overflow")
  endif()
  add_compile_options(-fsanitize=${FP_SANITIZERS} -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${FP_SANITIZERS})
endif()

# MRPT 2.5 from Debian 12. Its targets do not carry OpenCV's include directories, so OpenCV is
# found separately (docs/design.md "MRPT pitfalls").
find_package(MRPT 2.5 REQUIRED COMPONENTS config system math poses obs maps graphs slam opengl)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d)
find_package(Ceres REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# TCLAP ships header-only inside MRPT (no CMake package of its own).
find_path(TCLAP_INCLUDE_DIR mrpt/3rdparty/tclap/CmdLine.h PATHS /usr/include/mrpt/tclap/include REQUIRED)

add_subdirectory(libfp)
if(FP_FUZZ)
  add_subdirectory(test/fuzz)
  return()
endif()
if(FP_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(FP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(test)
endif()
if(FP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(test/benchmark)
endif()
