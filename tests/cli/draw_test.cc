// `pocsynth draw` and `export` as a person uses them: the 27 literature
// mechanisms drawn still and animated, each SVG rendered by rsvg-convert and
// its pixels read back (picture not blank, every leg's colour on it),
// every animated SVG holding an animation, every MJCF written; bad input.
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "draw/mechanism_drawing.h"
#include "tests/support/rendered_image.h"
#include "tests/support/run_command.h"

namespace pocsynth {
namespace {

using testing::RunPocsynth;
using testing::ShellQuote;

// The picture band of the default drawing (DrawingOptions::picture_height)
// at the rendered width: rsvg-convert -w 450 halves the 900 px page.
constexpr int kRenderWidth = 450;
constexpr int kPictureRows = 300;
// A picture with only a few strokes on it covers well over 1 % of its band
// (links 2 px wide across ~400 px, axis glyphs, translucent polygons); an
// empty one covers none.
constexpr double kMinInk = 0.01;
// Leg colours are drawn flat (links, cylinders, sliders); antialiased edges
// and translucent overlays shift a pixel by a few levels per channel.
constexpr int kColourTolerance = 24;
constexpr int kMinLegPixels = 20;

struct Reference {
  std::string name;
  std::string json;
  int legs;
  int dof;
};

std::vector<Reference> LoadReferences() {
  std::ifstream in(std::string(POCSYNTH_TEST_DATA_DIR) + "/reference_mechanisms.json");
  const auto doc = nlohmann::json::parse(in);
  std::vector<Reference> refs;
  for (const auto& entry : doc) {
    nlohmann::json file = {{"name", entry["name"]}, {"legs", entry["legs"]}};
    if (entry.contains("base")) file["base"] = entry["base"];
    if (entry.contains("platform")) file["platform"] = entry["platform"];
    int legs = 0;
    for (const auto& leg : entry["legs"]) legs += leg.value("count", 1);
    refs.push_back({entry["name"], file.dump(), legs, entry["dof"]});
  }
  return refs;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class DrawReference : public ::testing::TestWithParam<Reference> {
 protected:
  void SetUp() override {
    stem_ = ::testing::TempDir() + "pocsynth_draw_" + std::to_string(::getpid()) + "_" +
            std::to_string(std::hash<std::string>{}(GetParam().name));
    file_ = stem_ + ".json";
    std::ofstream(file_) << GetParam().json;
  }
  void TearDown() override {
    for (const char* ext : {".json", ".svg", ".png", ".xml"}) std::remove((stem_ + ext).c_str());
  }
  std::string stem_, file_;
};

void ExpectRenderedPicture(const std::string& svg, const std::string& png, int legs) {
  std::string error;
  const auto image = testing::RenderSvg(svg, png, kRenderWidth, &error);
  ASSERT_TRUE(image.has_value()) << error;
  EXPECT_EQ(image->width, kRenderWidth);
  EXPECT_GT(image->height, kPictureRows);  // the caption band below
  const int white = testing::CountColour(*image, "#ffffff", 2, 0, kPictureRows);
  const double ink = 1.0 - static_cast<double>(white) / (kRenderWidth * kPictureRows);
  EXPECT_GT(ink, kMinInk) << svg;
  for (int l = 0; l < legs; ++l) {
    EXPECT_GT(testing::CountColour(*image, draw::LegColour(l), kColourTolerance, 0, kPictureRows),
              kMinLegPixels)
        << "leg " << l + 1 << " of " << svg;
  }
}

TEST_P(DrawReference, StillPictureRenders) {
  const auto run = RunPocsynth("draw " + ShellQuote(file_) + " -o " + ShellQuote(stem_ + ".svg"));
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string svg = ReadText(stem_ + ".svg");
  EXPECT_EQ(svg.find("<animate"), std::string::npos);
  EXPECT_NE(svg.find(GetParam().name.substr(0, 10)), std::string::npos);  // the caption
  ExpectRenderedPicture(stem_ + ".svg", stem_ + ".png", GetParam().legs);
}

TEST_P(DrawReference, AnimationMovesOrSaysRigid) {
  const auto run =
      RunPocsynth("draw " + ShellQuote(file_) + " --animate -o " + ShellQuote(stem_ + ".svg"));
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string svg = ReadText(stem_ + ".svg");
  // A rigid mechanism comes out still and says so; a mobile one moves
  // wherever the numeric check found a full-cycle motion, and otherwise says
  // why it is still.
  const auto check = RunPocsynth("analyze " + ShellQuote(file_) + " --json --verify");
  ASSERT_EQ(check.status, 0) << check.err;
  const bool full_cycle = nlohmann::json::parse(check.out)["numeric"]["full_cycle"];
  const bool still = svg.find("<animate") == std::string::npos;
  if (GetParam().dof == 0) {
    EXPECT_TRUE(still);
    EXPECT_NE(svg.find("Rigid: a still picture"), std::string::npos);
    EXPECT_NE(run.out.find("Rigid"), std::string::npos);
  } else if (full_cycle) {
    EXPECT_FALSE(still) << run.out;
  }
  if (still && GetParam().dof > 0) {
    EXPECT_NE(svg.find("Still picture: no finite motion found"), std::string::npos);
  }
  if (!still) {
    EXPECT_NE(svg.find("Animated: "), std::string::npos);
    // The platform moves: its outline (a polygon from three legs on) has an
    // animation.
    if (GetParam().legs >= 3) {
      EXPECT_NE(svg.find("attributeName=\"points\""), std::string::npos);
    }
  }
  ExpectRenderedPicture(stem_ + ".svg", stem_ + ".png", GetParam().legs);
}

TEST_P(DrawReference, MjcfExportWritesAModel) {
  const auto run =
      RunPocsynth("export " + ShellQuote(file_) + " --mjcf -o " + ShellQuote(stem_ + ".xml"));
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string xml = ReadText(stem_ + ".xml");
  EXPECT_NE(xml.find("<mujoco model="), std::string::npos);
  EXPECT_NE(xml.find("</mujoco>"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Literature, DrawReference, ::testing::ValuesIn(LoadReferences()),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name + "_" + std::to_string(info.index);
                         });

TEST(DrawCommand, LegOptionsAndNotationGiveTheSamePicture) {
  const std::string a = ::testing::TempDir() + "pocsynth_draw_a.svg";
  const std::string b = ::testing::TempDir() + "pocsynth_draw_b.svg";
  ASSERT_EQ(RunPocsynth("draw --leg 'R||R||R||P' --legs 3 --base coplanar -o " + ShellQuote(a))
                .status,
            0);
  ASSERT_EQ(RunPocsynth("draw --mechanism '3-R||R||R||P, base coplanar' -o " + ShellQuote(b))
                .status,
            0);
  const std::string svg_a = ReadText(a), svg_b = ReadText(b);
  // The same picture; only the title differs (none given vs the notation).
  EXPECT_EQ(svg_a.substr(0, svg_a.find("<rect x=\"0\" y=\"600\"")),
            svg_b.substr(0, svg_b.find("<rect x=\"0\" y=\"600\"")));
  std::remove(a.c_str());
  std::remove(b.c_str());
}

TEST(DrawCommand, MixedLegNotationIsTheFile) {
  const std::string a = ::testing::TempDir() + "pocsynth_draw_mixed_a.svg";
  const std::string b = ::testing::TempDir() + "pocsynth_draw_mixed_b.svg";
  const std::string file = std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples/tricept.json";
  ASSERT_EQ(RunPocsynth("draw " + ShellQuote(file) + " -o " + ShellQuote(a)).status, 0);
  const auto run = RunPocsynth("draw --mechanism 'U-P-S x3 + R_|_R_|_P' -o " + ShellQuote(b));
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string svg_a = ReadText(a), svg_b = ReadText(b);
  EXPECT_EQ(svg_a.substr(0, svg_a.find("<rect x=\"0\" y=\"600\"")),
            svg_b.substr(0, svg_b.find("<rect x=\"0\" y=\"600\"")));
  std::remove(a.c_str());
  std::remove(b.c_str());
}

// The caption says which realisation is drawn; --geometry generic draws the
// numeric check's, and the model's first comment says the same.
TEST(DrawCommand, PresentationByDefaultGenericOnRequest) {
  const std::string shown = ::testing::TempDir() + "pocsynth_draw_presentation.svg";
  const std::string generic = ::testing::TempDir() + "pocsynth_draw_generic.svg";
  const std::string model = ::testing::TempDir() + "pocsynth_draw_presentation.xml";
  ASSERT_EQ(RunPocsynth("draw --mechanism 'Tsai 3-UPU' -o " + ShellQuote(shown)).status, 0);
  ASSERT_EQ(
      RunPocsynth("draw --mechanism 'Tsai 3-UPU' --geometry generic -o " + ShellQuote(generic))
          .status,
      0);
  const auto run = RunPocsynth("export --mechanism 'Tsai 3-UPU' --mjcf -o " + ShellQuote(model));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("; presentation realisation -> "), std::string::npos) << run.out;
  // Motors as engineers choose them: the legs' P, as Tsai's 3-UPU is built.
  EXPECT_NE(run.out.find("motors on L1.J3,L2.J3,L3.J3;"), std::string::npos) << run.out;
  EXPECT_NE(ReadText(shown).find("Presentation realisation: equal legs at equal angles about z"),
            std::string::npos);
  EXPECT_NE(ReadText(generic).find("Generic realisation, seed "), std::string::npos);
  EXPECT_NE(ReadText(model).find("the presentation realisation"), std::string::npos);
  // The 3-PRS's symmetric R axes would all meet: the generic one, and why.
  const std::string folded = ::testing::TempDir() + "pocsynth_draw_3_prs.svg";
  ASSERT_EQ(RunPocsynth("draw --mechanism 3-PRS -o " + ShellQuote(folded)).status, 0);
  EXPECT_NE(ReadText(folded).find("not the presentation one: no textbook layout keeps the "
                                  "relations (L1.J2 and L2.J2 intersect"),
            std::string::npos);
  for (const std::string& f : {shown, generic, model, folded}) std::remove(f.c_str());
}

TEST(DrawCommand, BadInputIsOneLineAndStatusTwo) {
  for (const std::string& args :
       {std::string("draw --leg 'R%R' -o /tmp/x.svg"), std::string("draw --leg R-R"),
        std::string("draw /nonexistent.json -o /tmp/x.svg"),
        std::string("draw --mechanism '3-R||R, bottom coplanar' -o /tmp/x.svg"),
        std::string("draw --mechanism '9-R||R' -o /tmp/x.svg"),
        std::string("draw --mechanism 'R-R x4 + R x3' -o /tmp/x.svg"),
        std::string("draw --leg R --mechanism R -o /tmp/x.svg"),
        std::string("export --leg R-R -o /tmp/x.xml"),
        std::string("draw --db /nonexistent.db --id 3 -o /tmp/x.svg"),
        std::string("draw --id 3 -o /tmp/x.svg"),
        std::string("draw --mechanism Tricept --geometry textbook -o /tmp/x.svg"),
        std::string("export --mechanism Tricept --mjcf --geometry x -o /tmp/x.xml")}) {
    const auto run = RunPocsynth(args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_TRUE(run.out.empty()) << args;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << args << ": " << run.err;
  }
}

}  // namespace
}  // namespace pocsynth
