# draw: SVG pictures of a mechanism's realisation (still or animated); text
# with fmt, no rendering library. Below cli, above engine.
add_library(pocsynth_draw
  svg_canvas.cc
  label_layout.cc
  mechanism_geometry.cc
  animation_poses.cc
  mechanism_drawing.cc
  html_report.cc)
target_include_directories(pocsynth_draw PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(pocsynth_draw PUBLIC cxx_std_20)
target_link_libraries(pocsynth_draw
  PUBLIC pocsynth_engine
  PRIVATE fmt::fmt pocsynth_warnings)
