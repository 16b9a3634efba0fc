# engine: the analysis of one mechanism. Knows nothing of TBB or SQLite. One
# library in rooms, each a folder; a room includes only the rooms above it in
# this list, and no two units include each other, directly or around a cycle
# (tests/engine/include_graph_test.cc checks both):
#   error.h, check.h, random.h, result_status.h  shared basics
#   model/        topology codes, relation closure, legs, the mechanism
#   notation/     chain, mechanism-notation and JSON readers and printers
#   realisation/  generic geometry of the relations (directions, then axes),
#                 and the presentation layout of pictures and models
#   numeric/      subspaces, twists, ranks, loop kinematics, first and second
#                 order, finite mobility and motion, the screw check
#   poc/          the POC rules of the seed paper (leg POC, intersections,
#                 loops, named directions) with their route's finite mobility
#   analysis/     what combines the routes: engine agreement, actuation,
#                 degenerate geometry, the geometry shown and the parasitic
#                 motion named in it, the one analysis sequence and the
#                 summary a catalogue row stores
# The files of examples/ are embedded, so that `--mechanism NAME` finds the
# literature mechanisms wherever the program runs; editing one re-runs the
# configure step.
file(GLOB POCSYNTH_EXAMPLE_JSON CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.json)
list(SORT POCSYNTH_EXAMPLE_JSON)
set(POCSYNTH_EXAMPLE_FILES "")
foreach(example ${POCSYNTH_EXAMPLE_JSON})
  get_filename_component(example_name ${example} NAME)
  file(READ ${example} example_text)
  string(APPEND POCSYNTH_EXAMPLE_FILES
    "    {\"${example_name}\", R\"pocsynth_example(${example_text})pocsynth_example\"},\n")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${POCSYNTH_EXAMPLE_JSON})
configure_file(notation/example_files.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/engine/notation/example_files.h @ONLY)

add_library(pocsynth_engine
  model/topology.cc
  model/closure.cc
  model/leg_closure.cc
  model/closed_leg.cc
  model/mechanism.cc
  notation/chain_notation.cc
  notation/mechanism_json.cc
  notation/json_limits.cc
  notation/mechanism_notation.cc
  notation/named_mechanisms.cc
  realisation/direction_realisation.cc
  realisation/geometric_realisation.cc
  realisation/forced_relations.cc
  realisation/presentation_realisation.cc
  numeric/subspace.cc
  numeric/rank.cc
  numeric/twist_space.cc
  numeric/loop_kinematics.cc
  numeric/second_order.cc
  numeric/relation_residuals.cc
  numeric/first_order.cc
  numeric/finite_mobility.cc
  numeric/finite_motion.cc
  numeric/screw_check.cc
  poc/leg_poc.cc
  poc/direction_names.cc
  poc/leg_poc_code.cc
  poc/symbolic_leg_model.cc
  poc/symbolic_poc.cc
  poc/mobility.cc
  poc/arrangement_directions.cc
  analysis/actuation.cc
  analysis/shown_geometry.cc
  analysis/parasitic_motion.cc
  analysis/motor_choice.cc
  analysis/degenerate_geometry.cc
  analysis/realisation_vote.cc
  analysis/mechanism_summary.cc
  analysis/mechanism_analysis.cc
)
target_include_directories(pocsynth_engine PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_features(pocsynth_engine PUBLIC cxx_std_20)
target_link_libraries(pocsynth_engine
  PUBLIC Eigen3::Eigen fmt::fmt
  PRIVATE nlohmann_json::nlohmann_json pocsynth_warnings)
