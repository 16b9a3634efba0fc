# One GoogleTest executable per test file (tests/<module>/<unit>_test.cc);
# reference data lives in tests/data/.
include(GoogleTest)

file(GLOB POCSYNTH_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cc)

foreach(source ${POCSYNTH_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  get_filename_component(dir ${source} DIRECTORY)
  get_filename_component(module ${dir} NAME)
  set(target ${module}_${name})
  add_executable(${target} ${source})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE
    pocsynth_cli_report pocsynth_engine pocsynth_enumerate pocsynth_catalog
    pocsynth_draw pocsynth_mjcf nlohmann_json::nlohmann_json
    GTest::gtest GTest::gtest_main pocsynth_warnings)
  target_compile_definitions(${target} PRIVATE
    POCSYNTH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    POCSYNTH_BINARY="$<TARGET_FILE:pocsynth>")
  add_dependencies(${target} pocsynth)
  # The MJCF models are loaded by MuJoCo's own library where it is installed.
  if(target STREQUAL "mjcf_mjcf_model_test" AND mujoco_FOUND)
    target_link_libraries(${target} PRIVATE mujoco::mujoco)
    target_compile_definitions(${target} PRIVATE POCSYNTH_HAVE_MUJOCO=1)
  endif()
  # The input-limit cases must finish in bounded time: a hang or a quadratic
  # parse fails them by this timeout rather than by a timed assertion.
  set(timeout "")
  if(target STREQUAL "cli_input_limits_test")
    set(timeout PROPERTIES TIMEOUT 60)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 ${timeout})
endforeach()

# The Slurm job-array test starts a single-node cluster (root; installs
# slurmctld, slurmd and munge from Debian when missing); skipped elsewhere.
add_test(NAME SlurmArray.ShardsMergeToTheSingleProcessCatalogue
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_array_test.sh
          $<TARGET_FILE:pocsynth> ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmArray.ShardsMergeToTheSingleProcessCatalogue PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
