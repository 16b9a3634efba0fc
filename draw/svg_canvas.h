// An SVG document of primitives that may move: each primitive takes its
// geometry per frame, and an attribute that changes between frames gets a
// SMIL <animate> element that loops through the frames (plays in browsers;
// static renderers such as rsvg-convert show the first frame).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace pocsynth::draw {

/// Text safe inside an XML attribute or element.
std::string XmlEscape(const std::string& text);

using Point2 = Eigen::Vector2d;  ///< SVG user units (pixels), y down

class SvgCanvas {
 public:
  /// `frames` geometry values per primitive (1 = a still picture);
  /// `seconds_per_frame` the animation's pace.
  SvgCanvas(int width, int height, int frames, double seconds_per_frame = 0.12);

  int frames() const { return frames_; }

  /// A line through per-frame end points; `style` is the inline attributes
  /// (`stroke="#000" stroke-width="2"`).
  void Line(const std::vector<Point2>& from, const std::vector<Point2>& to,
            const std::string& style);
  void Circle(const std::vector<Point2>& center, double radius, const std::string& style);
  /// A closed polygon; every frame has the same number of corners.
  void Polygon(const std::vector<std::vector<Point2>>& corners, const std::string& style);
  /// Text anchored at per-frame positions.
  void Text(const std::vector<Point2>& at, const std::string& text, const std::string& style);
  /// Fixed content (caption, background); `markup` is SVG, already escaped.
  void Raw(const std::string& markup);

  /// Whether some primitive moves (the document holds an <animate>).
  bool animated() const { return animated_; }
  /// The whole document.
  std::string Document() const;

 private:
  // The attribute, and an <animate> child when its per-frame values differ.
  std::string Attribute(const std::string& name, const std::vector<std::string>& values,
                        std::string& animation);

  int width_;
  int height_;
  int frames_;
  double seconds_per_frame_;
  bool animated_ = false;
  std::string body_;
};

}  // namespace pocsynth::draw
