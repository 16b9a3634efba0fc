// SVG text with fmt; one <animate> per moving attribute, values per frame.
#include "draw/svg_canvas.h"

#include <fmt/format.h>

#include "engine/check.h"

namespace pocsynth::draw {

namespace {

std::string Number(double v) {
  // One decimal of a pixel is below what a screen shows; -0 reads badly.
  const std::string text = fmt::format("{:.1f}", v);
  return text == "-0.0" ? "0.0" : text;
}

std::string PointsText(const std::vector<Point2>& corners) {
  std::string text;
  for (const Point2& p : corners) {
    text += fmt::format("{}{},{}", text.empty() ? "" : " ", Number(p.x()), Number(p.y()));
  }
  return text;
}

}  // namespace

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgCanvas::SvgCanvas(int width, int height, int frames, double seconds_per_frame)
    : width_(width), height_(height), frames_(frames), seconds_per_frame_(seconds_per_frame) {
  POCSYNTH_CHECK(frames >= 1);
}

std::string SvgCanvas::Attribute(const std::string& name, const std::vector<std::string>& values,
                                 std::string& animation) {
  POCSYNTH_CHECK(static_cast<int>(values.size()) == frames_);
  bool moves = false;
  for (const std::string& v : values) moves = moves || v != values.front();
  if (moves) {
    // The loop closes on the first frame again, so it plays without a jump.
    std::string list;
    for (const std::string& v : values) list += v + ";";
    list += values.front();
    animation += fmt::format(
        "<animate attributeName=\"{}\" dur=\"{:.2f}s\" repeatCount=\"indefinite\" "
        "values=\"{}\"/>",
        name, seconds_per_frame_ * frames_, list);
    animated_ = true;
  }
  return fmt::format(" {}=\"{}\"", name, values.front());
}

void SvgCanvas::Line(const std::vector<Point2>& from, const std::vector<Point2>& to,
                     const std::string& style) {
  std::vector<std::string> x1, y1, x2, y2;
  for (int f = 0; f < frames_; ++f) {
    x1.push_back(Number(from[f].x()));
    y1.push_back(Number(from[f].y()));
    x2.push_back(Number(to[f].x()));
    y2.push_back(Number(to[f].y()));
  }
  std::string animation;
  std::string attributes = Attribute("x1", x1, animation) + Attribute("y1", y1, animation) +
                           Attribute("x2", x2, animation) + Attribute("y2", y2, animation);
  body_ += animation.empty()
               ? fmt::format("<line{} {}/>\n", attributes, style)
               : fmt::format("<line{} {}>{}</line>\n", attributes, style, animation);
}

void SvgCanvas::Circle(const std::vector<Point2>& center, double radius, const std::string& style) {
  std::vector<std::string> cx, cy;
  for (int f = 0; f < frames_; ++f) {
    cx.push_back(Number(center[f].x()));
    cy.push_back(Number(center[f].y()));
  }
  std::string animation;
  std::string attributes = Attribute("cx", cx, animation) + Attribute("cy", cy, animation);
  body_ += animation.empty() ? fmt::format("<circle{} r=\"{}\" {}/>\n", attributes,
                                           Number(radius), style)
                             : fmt::format("<circle{} r=\"{}\" {}>{}</circle>\n", attributes,
                                           Number(radius), style, animation);
}

void SvgCanvas::Polygon(const std::vector<std::vector<Point2>>& corners,
                        const std::string& style) {
  std::vector<std::string> points;
  for (int f = 0; f < frames_; ++f) points.push_back(PointsText(corners[f]));
  std::string animation;
  const std::string attributes = Attribute("points", points, animation);
  body_ += animation.empty()
               ? fmt::format("<polygon{} {}/>\n", attributes, style)
               : fmt::format("<polygon{} {}>{}</polygon>\n", attributes, style, animation);
}

void SvgCanvas::Text(const std::vector<Point2>& at, const std::string& text,
                     const std::string& style) {
  std::vector<std::string> x, y;
  for (int f = 0; f < frames_; ++f) {
    x.push_back(Number(at[f].x()));
    y.push_back(Number(at[f].y()));
  }
  std::string animation;
  const std::string attributes = Attribute("x", x, animation) + Attribute("y", y, animation);
  body_ += fmt::format("<text{} {}>{}{}</text>\n", attributes, style, XmlEscape(text), animation);
}

void SvgCanvas::Raw(const std::string& markup) { body_ += markup; }

std::string SvgCanvas::Document() const {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n{2}</svg>\n",
      width_, height_, body_);
}

}  // namespace pocsynth::draw
