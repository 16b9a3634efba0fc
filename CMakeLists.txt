# pocsynth: type synthesis of parallel mechanisms (POC method + screw-theory check).
cmake_minimum_required(VERSION 3.22)
project(pocsynth VERSION 0.1.0 LANGUAGES CXX)

option(POCSYNTH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(POCSYNTH_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(POCSYNTH_BUILD_PROGRAM
  "Build the catalogue, the enumerator and the pocsynth program (the tests need them)" ON)
option(POCSYNTH_BUILD_FUZZERS "Build the libFuzzer targets (clang) as bounded ctest runs" OFF)
option(POCSYNTH_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(TBB REQUIRED)

add_library(pocsynth_warnings INTERFACE)
target_compile_options(pocsynth_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Sanitizers instrument every object and the link, or ASan misses (and
# misreports) accesses through uninstrumented code: hence directory-wide.
include(cmake/sanitizers.cmake)

if(POCSYNTH_BUILD_TESTS AND NOT POCSYNTH_BUILD_PROGRAM)
  message(FATAL_ERROR "POCSYNTH_BUILD_TESTS needs POCSYNTH_BUILD_PROGRAM=ON")
endif()

add_subdirectory(engine)
if(POCSYNTH_BUILD_PROGRAM)
  add_subdirectory(catalog)
  add_subdirectory(enumerate)
  add_subdirectory(cli)
endif()

if(POCSYNTH_BUILD_TESTS OR POCSYNTH_BUILD_FUZZERS)
  enable_testing()
endif()
if(POCSYNTH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(POCSYNTH_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(POCSYNTH_BUILD_BENCH AND POCSYNTH_BUILD_PROGRAM)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
