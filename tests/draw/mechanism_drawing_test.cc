// The drawing of 2 to 6 legs: every joint labelled, every leg in its colour,
// nothing of the picture inside the caption band or outside the page.
#include "draw/mechanism_drawing.h"

#include <regex>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "draw/animation_poses.h"
#include "engine/notation/mechanism_json.h"

namespace pocsynth::draw {
namespace {

struct Case {
  std::vector<std::string> legs;
  std::string base, platform;
};

std::vector<draw::MechanismGeometry> Frames(const engine::Mechanism& m, bool animate) {
  const engine::Realisation display = draw::DisplayRealisation(m);
  if (!animate) return {draw::PlaceAt(m, display)};
  return draw::SampleAnimation(m, display, draw::kAnimationPoses, draw::kAnimationStep,
                                 display.seed)
      .frames;
}

// Every coordinate of the picture part of the document: y-like attributes
// and their animation values, x-like the same.
void CoordinatesOf(const std::string& picture, std::vector<double>& xs, std::vector<double>& ys) {
  const std::regex attribute("\\b(x|y|x1|y1|x2|y2|cx|cy)=\"(-?[0-9.]+)\"");
  for (auto it = std::sregex_iterator(picture.begin(), picture.end(), attribute);
       it != std::sregex_iterator(); ++it) {
    ((*it)[1].str().find('x') != std::string::npos ? xs : ys).push_back(std::stod((*it)[2]));
  }
  const std::regex animation("attributeName=\"(x|y|x1|y1|x2|y2|cx|cy)\"[^>]*values=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(picture.begin(), picture.end(), animation);
       it != std::sregex_iterator(); ++it) {
    std::stringstream values((*it)[2].str());
    std::string v;
    while (std::getline(values, v, ';')) {
      ((*it)[1].str().find('x') != std::string::npos ? xs : ys).push_back(std::stod(v));
    }
  }
}

class DrawingCase : public ::testing::TestWithParam<Case> {};

TEST_P(DrawingCase, PictureStaysAboveTheCaptionWithEveryLabelAndColour) {
  const Case& c = GetParam();
  const engine::Mechanism m(engine::SpecFromTexts(c.legs, c.base, c.platform));
  for (bool animate : {false, true}) {
    const DrawingOptions options;
    Caption caption{"title", {"a line"}, c.legs};
    const Drawing drawing = DrawMechanism(Frames(m, animate), caption, options);
    EXPECT_EQ(drawing.animated, animate);
    const std::string band = "<rect x=\"0\" y=\"" + std::to_string(options.picture_height) + "\"";
    const auto caption_at = drawing.svg.find(band);
    ASSERT_NE(caption_at, std::string::npos);
    const std::string picture = drawing.svg.substr(0, caption_at);
    std::vector<double> xs, ys;
    CoordinatesOf(picture, xs, ys);
    ASSERT_GT(ys.size(), 10u);
    for (double y : ys) {
      EXPECT_GE(y, 0.0);
      // A label's baseline sits inside the picture with its descent.
      EXPECT_LE(y, options.picture_height - 2.0);
    }
    for (double x : xs) {
      EXPECT_GE(x, 0.0);
      EXPECT_LE(x, options.width);
    }
    for (int l = 0; l < m.leg_count(); ++l) {
      EXPECT_NE(picture.find(LegColour(l)), std::string::npos) << l;
      EXPECT_NE(picture.find(fmt::format(">L{}.J1", l + 1)), std::string::npos) << l;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    LegCounts, DrawingCase,
    ::testing::Values(Case{{"R||R", "R||R"}, "parallel", "general"},
                      Case{{"R_|_P-S", "R_|_P-S", "R_|_P-S"}, "general", "general"},
                      Case{{"R||R||R-R||R", "R||R||R-R||R", "R||R||R-R||R", "R||R||R-R||R"},
                           "parallel", "general"},
                      Case{{"R||R||R-R||R", "R||R||R-R||R", "R||R||R-R||R", "R||R||R-R||R",
                            "R||R||R-R||R"},
                           "parallel", "general"},
                      Case{{"U-P-S", "U-P-S", "U-P-S", "U-P-S", "U-P-S", "U-P-S"}, "general",
                           "general"}));

}  // namespace
}  // namespace pocsynth::draw
