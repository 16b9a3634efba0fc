# enumerate: leg generator, mechanism sources, per-item analysis and the
# oneTBB pipeline. Uses engine; knows nothing of SQLite (results leave
# through the BatchSink seam, which catalog/enumeration_sink implements).
add_library(pocsynth_enumerate
  job_legs.cc
  leg_check.cc
  leg_generator.cc
  leg_keeping.cc
  shard_plan.cc
  mechanism_source.cc
  item_analysis.cc
  pipeline.cc
  progress_estimate.cc
  symbolic_screen.cc
)
target_include_directories(pocsynth_enumerate PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(pocsynth_enumerate PUBLIC cxx_std_20)
target_link_libraries(pocsynth_enumerate
  PUBLIC pocsynth_engine TBB::tbb
  PRIVATE fmt::fmt pocsynth_warnings)
