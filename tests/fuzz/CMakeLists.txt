# libFuzzer targets (POCSYNTH_BUILD_FUZZERS, clang), each registered as a ctest
# run of bounded time that fails on any finding. The seed corpus in
# corpus/<name>/ is read only; what the fuzzer adds goes to the build tree.
set(POCSYNTH_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz test runs under ctest")

add_library(pocsynth_fuzz_oracle STATIC leg_round_trip.cc)
target_include_directories(pocsynth_fuzz_oracle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pocsynth_fuzz_oracle PUBLIC pocsynth_engine PRIVATE pocsynth_warnings)

# The working corpora and crash artifacts, made before any fuzz test runs (a
# fresh build tree, or one whose fuzz/ folder was removed).
add_test(NAME Fuzz.WorkingDirectories
  COMMAND ${CMAKE_COMMAND} -E make_directory
          ${CMAKE_CURRENT_BINARY_DIR}/chain_parser/corpus
          ${CMAKE_CURRENT_BINARY_DIR}/matrix_reader/corpus
          ${CMAKE_CURRENT_BINARY_DIR}/mechanism_json/corpus)
set_tests_properties(Fuzz.WorkingDirectories PROPERTIES FIXTURES_SETUP fuzz_dirs LABELS fuzz)

add_custom_target(pocsynth_fuzzers)
foreach(name chain_parser matrix_reader mechanism_json)
  set(target ${name}_fuzzer)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE pocsynth_fuzz_oracle pocsynth_engine pocsynth_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(pocsynth_fuzzers ${target})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name})
  # -timeout: one input taking seconds is a hang (the slowest seed takes
  # milliseconds); -rss_limit_mb: the limit of libFuzzer's default, stated.
  add_test(NAME Fuzz.${name}
    COMMAND ${target}
            -max_total_time=${POCSYNTH_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
            -max_len=4096 -print_final_stats=1
            -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict
            -artifact_prefix=${work}/
            ${work}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  math(EXPR test_timeout "${POCSYNTH_FUZZ_SECONDS} + 120")
  set_tests_properties(Fuzz.${name} PROPERTIES
    FIXTURES_REQUIRED fuzz_dirs LABELS fuzz TIMEOUT ${test_timeout})
endforeach()
