// `pocsynth report`: the page of `query --poc 1T2R --legs 3 --limit 20`,
// rendered by headless Chromium: the screenshot shows 20 drawings (their
// caption bands counted in the pixels). Skipped when chromium is absent.
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "draw/mechanism_drawing.h"
#include "tests/support/rendered_image.h"
#include "tests/support/run_command.h"

namespace pocsynth {
namespace {

using testing::RunPocsynth;
using testing::Shell;
using testing::ShellQuote;

// The caption band of every drawing is #f4f4f4 (nothing else on the page
// has that colour); at the page's scale a band is well over 150 px wide and
// 10 px high.
constexpr const char* kBandColour = "#f4f4f4";
// A band's long runs are interrupted by its text lines (several dense lines
// in a row at the page's scale: tens of rows); two drawings' bands in one
// column are hundreds of rows apart (a caption and a picture in between).
constexpr int kMinBandWidth = 150;
constexpr int kMinBandRows = 10;
constexpr int kMaxTextRows = 60;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Separate regions of wide horizontal runs of the band colour.
int CountBands(const testing::Image& image) {
  struct Region {
    int x0 = 0, x1 = 0, last_row = 0, rows = 0;  // horizontal extent, rows seen
  };
  std::vector<Region> regions;
  const testing::Rgb colour = testing::ParseColour(kBandColour);
  for (int y = 0; y < image.height; ++y) {
    int run = 0;
    for (int x = 0; x <= image.width; ++x) {
      const bool band = x < image.width && testing::Near(image.At(x, y), colour, 2);
      if (band) {
        ++run;
        continue;
      }
      if (run >= kMinBandWidth) {
        // A run joins the region it overlaps (runs of one band start at its
        // left edge or after a word of its text).
        const int start = x - run;
        auto it = std::find_if(regions.begin(), regions.end(), [&](const Region& r) {
          return y - r.last_row <= kMaxTextRows && start < r.x1 && x > r.x0;
        });
        if (it == regions.end()) {
          regions.push_back({start, x, y, 1});
        } else {
          it->x0 = std::min(it->x0, start);
          it->x1 = std::max(it->x1, x);
          if (it->last_row != y) ++it->rows;
          it->last_row = y;
        }
      }
      run = 0;
    }
  }
  return static_cast<int>(std::count_if(regions.begin(), regions.end(),
                                        [](const Region& r) { return r.rows >= kMinBandRows; }));
}

TEST(ReportCommand, TwentyDrawingsRenderInChromium) {
  const std::string stem = ::testing::TempDir() + "pocsynth_report_" + std::to_string(::getpid());
  const std::string db = stem + ".db", html = stem + ".html", png = stem + ".png";
  // The finite results (since the finite-mobility engine) leave only 3
  // three-legged 1T2R rows among legs of up to 4 joints; target-driven
  // synthesis with the literature's 1T2R legs (3-RPS, 3-PRS, Tricept) gives
  // more than 20 in a fraction of a second. --verify none keeps it short.
  ASSERT_EQ(RunPocsynth("enumerate --db " + ShellQuote(db) +
                        " --target 1T2R --legs 3 --max-joints 3 --with-leg U-P-S"
                        " --with-leg 'R_|_P-S' --with-leg 'P_|_R-S' --with-leg 'R_|_R_|_P'"
                        " --verify none").status,
            0);
  const auto run = RunPocsynth("report --db " + ShellQuote(db) +
                               " --poc 1T2R --legs 3 --limit 20 -o " + ShellQuote(html));
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string page = ReadText(html);
  EXPECT_EQ(Count(page, "<figure class=\"mechanism\">"), 20);
  EXPECT_EQ(Count(page, "<svg "), 20);
  EXPECT_EQ(Count(page, "pocsynth analyze --leg"), 20);
  // Self-contained: nothing is fetched (the only URLs are SVG namespaces).
  EXPECT_EQ(Count(page, "src="), 0);
  EXPECT_EQ(Count(page, "href="), 0);
  EXPECT_EQ(Count(page, "http"), Count(page, "xmlns=\"http://www.w3.org/2000/svg\""));
  // A row drawn by --db/--id is the row drawn from its notation.
  const auto first = page.find("<h2>#");
  ASSERT_NE(first, std::string::npos);
  const std::string id = page.substr(first + 5, page.find(' ', first) - first - 5);
  const std::string notation =
      page.substr(page.find("  ", first) + 2, page.find("</h2>", first) - page.find("  ", first) - 2);
  ASSERT_EQ(RunPocsynth("draw --db " + ShellQuote(db) + " --id " + id + " -o " +
                        ShellQuote(stem + "_a.svg")).status, 0);
  ASSERT_EQ(RunPocsynth("draw --mechanism " + ShellQuote(notation) + " -o " +
                        ShellQuote(stem + "_b.svg")).status, 0);
  const std::string a = ReadText(stem + "_a.svg"), b = ReadText(stem + "_b.svg");
  EXPECT_EQ(a, b) << notation;
  EXPECT_EQ(RunPocsynth("export --db " + ShellQuote(db) + " --id " + id + " --mjcf -o " +
                        ShellQuote(stem + ".xml")).status, 0);
  EXPECT_EQ(RunPocsynth("draw --db " + ShellQuote(db) + " --id 999999999 -o " +
                        ShellQuote(stem + "_c.svg")).status, 2);
  for (const auto& f : {stem + "_a.svg", stem + "_b.svg", stem + ".xml"}) std::remove(f.c_str());
  if (Shell("command -v chromium >/dev/null 2>&1") != 0) {
    for (const auto& f : {db, html}) std::remove(f.c_str());
    GTEST_SKIP() << "chromium not installed: the page was written but not rendered";
  }
  ASSERT_EQ(Shell("timeout 60 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
                  "--window-size=1800,3200 --screenshot=" + ShellQuote(png) + " " +
                  ShellQuote("file://" + html) + " >/dev/null 2>&1"),
            0);
  std::string error;
  const auto image = testing::ReadPng(png, &error);
  ASSERT_TRUE(image.has_value()) << error;
  EXPECT_EQ(CountBands(*image), 20);
  for (int l = 0; l < 3; ++l) {
    EXPECT_GT(testing::CountColour(*image, draw::LegColour(l), 24, 0, image->height), 20 * 50)
        << "leg " << l + 1;
  }
  for (const auto& f : {db, html, png}) std::remove(f.c_str());
}

TEST(ReportCommand, AnimatedDrawingPlaysInChromium) {
  // The SMIL animation runs in a browser: screenshots at two moments of the
  // loop differ in the picture (virtual time: no waiting in the test).
  if (Shell("command -v chromium >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "chromium not installed";
  }
  const std::string stem = ::testing::TempDir() + "pocsynth_play_" + std::to_string(::getpid());
  const std::string file = std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples/tricept.json";
  ASSERT_EQ(RunPocsynth("draw " + ShellQuote(file) + " --animate -o " + ShellQuote(stem + ".svg"))
                .status,
            0);
  std::vector<testing::Image> shots;
  for (int ms : {100, 1600}) {
    const std::string png = stem + "_" + std::to_string(ms) + ".png";
    ASSERT_EQ(Shell("timeout 60 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
                    "--window-size=900,600 --virtual-time-budget=" + std::to_string(ms) +
                    " --screenshot=" + ShellQuote(png) + " " +
                    ShellQuote("file://" + stem + ".svg") + " >/dev/null 2>&1"),
              0);
    std::string error;
    const auto image = testing::ReadPng(png, &error);
    ASSERT_TRUE(image.has_value()) << error;
    shots.push_back(*image);
    std::remove(png.c_str());
  }
  std::remove((stem + ".svg").c_str());
  ASSERT_EQ(shots[0].width, shots[1].width);
  ASSERT_EQ(shots[0].height, shots[1].height);
  int changed = 0;
  for (int y = 0; y < shots[0].height; ++y) {
    for (int x = 0; x < shots[0].width; ++x) {
      const std::uint8_t* a = shots[0].At(x, y);
      const std::uint8_t* b = shots[1].At(x, y);
      changed += a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
    }
  }
  // A moved leg repaints thousands of pixels; a still page none.
  EXPECT_GT(changed, 1000);
}

}  // namespace
}  // namespace pocsynth
