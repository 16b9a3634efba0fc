# Sanitizer flags for POCSYNTH_SANITIZE (gcc or clang) and POCSYNTH_BUILD_FUZZERS
# (clang's libFuzzer); included once from the root before any target.

# -fno-sanitize-recover=all: a UBSan finding fails the test instead of
# printing a line that nobody reads.
set(POCSYNTH_SANITIZER_FLAGS
  -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)

if(POCSYNTH_SANITIZE)
  add_compile_options(${POCSYNTH_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

if(POCSYNTH_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR
      "POCSYNTH_BUILD_FUZZERS needs clang's libFuzzer, but the C++ compiler is "
      "${CMAKE_CXX_COMPILER_ID}: configure with -DCMAKE_CXX_COMPILER=clang++ "
      "(or `cmake --preset fuzz`); on Debian 12: apt-get install clang libclang-rt-14-dev")
  endif()
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
  check_cxx_source_compiles([[
    #include <cstddef>
    #include <cstdint>
    extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
  ]] POCSYNTH_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(NOT POCSYNTH_HAVE_LIBFUZZER)
    message(FATAL_ERROR
      "POCSYNTH_BUILD_FUZZERS: clang cannot link -fsanitize=fuzzer; on Debian 12 "
      "install the runtime: apt-get install libclang-rt-14-dev")
  endif()
  # Coverage instrumentation for the code under test (the engine); the
  # fuzzer's main is linked only into the fuzz targets (tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link ${POCSYNTH_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()
