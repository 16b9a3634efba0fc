// SvgCanvas: a still primitive has no animation; a moving one loops through
// its frames and back to the first.
#include "draw/svg_canvas.h"

#include <gtest/gtest.h>

namespace pocsynth::draw {
namespace {

TEST(SvgCanvas, StillPrimitiveHasNoAnimation) {
  SvgCanvas canvas(100, 80, 3);
  canvas.Line({Point2(1, 2), Point2(1, 2), Point2(1, 2)}, {Point2(5, 6), Point2(5, 6), Point2(5, 6)},
              "stroke=\"#000\"");
  EXPECT_FALSE(canvas.animated());
  EXPECT_EQ(canvas.Document().find("<animate"), std::string::npos);
  EXPECT_NE(canvas.Document().find("x1=\"1.0\" y1=\"2.0\" x2=\"5.0\" y2=\"6.0\""),
            std::string::npos);
}

TEST(SvgCanvas, MovingPrimitiveLoopsThroughItsFrames) {
  SvgCanvas canvas(100, 80, 3, 0.5);
  canvas.Circle({Point2(1, 2), Point2(3, 2), Point2(5, 2)}, 4.0, "fill=\"red\"");
  const std::string svg = canvas.Document();
  EXPECT_TRUE(canvas.animated());
  EXPECT_NE(svg.find("<animate attributeName=\"cx\" dur=\"1.50s\" repeatCount=\"indefinite\" "
                     "values=\"1.0;3.0;5.0;1.0\"/>"),
            std::string::npos)
      << svg;
  EXPECT_EQ(svg.find("attributeName=\"cy\""), std::string::npos);  // cy does not move
}

TEST(SvgCanvas, TextIsEscaped) {
  SvgCanvas canvas(10, 10, 1);
  canvas.Text({Point2(0, 0)}, "a<b & \"c\"", "");
  EXPECT_NE(canvas.Document().find("a&lt;b &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_EQ(XmlEscape("R_|_R"), "R_|_R");
}

}  // namespace
}  // namespace pocsynth::draw
