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
# Optional: the test that loads exported MJCF models in MuJoCo (Debian 12
# libmujoco-dev); without it that test is not built.
find_package(mujoco QUIET)
if(mujoco_FOUND)
  # Debian 12's package exports /usr/include/libqhull_r/ (from libqhull-dev,
  # not a dependency), which MuJoCo's public headers never include: keep only
  # the include directories that exist, or CMake refuses the target.
  get_target_property(mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(mujoco_existing_includes "")
  foreach(dir IN LISTS mujoco_includes)
    if(EXISTS "${dir}")
      list(APPEND mujoco_existing_includes "${dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${mujoco_existing_includes}")
endif()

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
  add_subdirectory(draw)
  add_subdirectory(mjcf)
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
