# mjcf: MuJoCo models (MJCF XML text) of a mechanism's realisation. Writes
# text only; MuJoCo itself is needed by the test that loads the models.
add_library(pocsynth_mjcf mjcf_model.cc)
target_include_directories(pocsynth_mjcf PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(pocsynth_mjcf PUBLIC cxx_std_20)
target_link_libraries(pocsynth_mjcf
  PUBLIC pocsynth_engine
  PRIVATE pocsynth_draw fmt::fmt pocsynth_warnings)
