# One GoogleTest executable per test file (tests/<module>/<unit>_test.cc);
# reference data lives in tests/data/. Every test is labelled with its module
# (engine, enumerate, catalog, cli, draw, mjcf), or with `long` instead (full
# enumerations, interrupted runs, a process per query; one label each, as
# gtest_discover_tests passes a label list on as two properties): the release
# suite runs them all, the sanitizer suite (CMakePresets.json) every test but
# the long ones, which still covers each module and each reader.
include(GoogleTest)

# The long tests of a test executable, as a GoogleTest filter ("*": all).
set(long_tests_cli_query_filters_test "*")
set(long_tests_cli_catalogue_faults_test
  "CatalogueFaultsTest.KillNine*:CatalogueFaultsTest.DiskFull*:CatalogueFaultsTest.CtrlC*:CatalogueFaultsTest.QueriesWhileARunWrites*")
set(long_tests_engine_declared_motion_check_test
  "DeclaredMotionCheck.AgreesWithTheCatalogueRowsOfTheDeclaredTopology")
set(long_tests_cli_enumerate_test
  "EnumerateTest.CtrlCStopsCleanlyAndResumes:EnumerateTest.KillNineThenResumeGivesTheUninterruptedCatalogue")

file(GLOB POCSYNTH_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cc)

foreach(source ${POCSYNTH_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  get_filename_component(dir ${source} DIRECTORY)
  get_filename_component(module ${dir} NAME)
  set(target ${module}_${name})
  # An executable of long tests only is not built where they do not run.
  if(POCSYNTH_SANITIZE AND long_tests_${target} STREQUAL "*")
    continue()
  endif()
  add_executable(${target} ${source})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE
    pocsynth_cli_report pocsynth_engine pocsynth_enumerate pocsynth_catalog pocsynth_catalog_sink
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
    set(timeout TIMEOUT 60)
  endif()
  if(NOT DEFINED long_tests_${target})
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module} ${timeout})
  elseif(long_tests_${target} STREQUAL "*")
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long)
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "${long_tests_${target}}"
                         PROPERTIES LABELS long)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${long_tests_${target}}"
                         PROPERTIES LABELS ${module} ${timeout})
  endif()
endforeach()

# The Slurm job-array test starts a single-node cluster (root; installs
# slurmctld, slurmd and munge from Debian when missing); skipped elsewhere.
add_test(NAME SlurmArray.ShardsMergeToTheSingleProcessCatalogue
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_array_test.sh
          $<TARGET_FILE:pocsynth> ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmArray.ShardsMergeToTheSingleProcessCatalogue PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE LABELS long)
