# cli: the pocsynth program: argument parsing, input resolution and printing.
# Uses engine, enumerate, catalog (and its enumeration sink), draw and mjcf;
# nothing below it uses cli.
add_library(pocsynth_cli_report analysis_report.cc actuation_report.cc degenerate_report.cc
  parasitic_report.cc)
target_link_libraries(pocsynth_cli_report
  PUBLIC pocsynth_engine nlohmann_json::nlohmann_json
  PRIVATE pocsynth_warnings)

add_library(pocsynth_cli_commands
  analyze_command.cc
  enumerate_command.cc
  mechanism_input.cc
  geometry_json.cc
  drawing_caption.cc
  draw_command.cc
  export_command.cc
  report_command.cc
  query_command.cc
  merge_command.cc
  bench_command.cc
  program_version.cc)
target_compile_definitions(pocsynth_cli_commands PRIVATE POCSYNTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(pocsynth_cli_commands
  PUBLIC pocsynth_cli_report pocsynth_enumerate pocsynth_catalog pocsynth_catalog_sink pocsynth_draw pocsynth_mjcf
         nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE TBB::tbb pocsynth_warnings)

add_executable(pocsynth main.cc)
target_link_libraries(pocsynth PRIVATE pocsynth_cli_report pocsynth_cli_commands CLI11::CLI11 pocsynth_warnings)
