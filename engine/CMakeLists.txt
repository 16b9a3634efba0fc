# engine: topology model, notation/matrix/JSON I/O, POC algebra, mobility,
# screw-theory check. Knows nothing of TBB or SQLite.
add_library(pocsynth_engine
  topology.cc
  closure.cc
  chain_notation.cc
  leg_closure.cc
  closed_leg.cc
  mechanism.cc
  mechanism_json.cc
  json_limits.cc
  direction_realisation.cc
  subspace.cc
  leg_poc.cc
  direction_names.cc
  mobility.cc
  actuation.cc
  twist_space.cc
  geometric_realisation.cc
  loop_kinematics.cc
  second_order.cc
  relation_residuals.cc
  finite_mobility.cc
  first_order.cc
  finite_motion.cc
  screw_check.cc
  degenerate_geometry.cc
  mechanism_notation.cc
  mechanism_summary.cc
  mechanism_analysis.cc
  arrangement_directions.cc
  mechanism_geometry.cc
  animation_poses.cc
)
target_include_directories(pocsynth_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(pocsynth_engine PUBLIC cxx_std_20)
target_link_libraries(pocsynth_engine
  PUBLIC Eigen3::Eigen fmt::fmt
  PRIVATE nlohmann_json::nlohmann_json pocsynth_warnings)
