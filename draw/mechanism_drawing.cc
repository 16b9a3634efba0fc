// Projection, fit to the picture area, glyphs per joint, labels, caption.
#include "draw/mechanism_drawing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "draw/label_layout.h"
#include "draw/svg_canvas.h"
#include "engine/check.h"

namespace pocsynth::draw {

namespace {

using engine::JointType;
using draw::MechanismGeometry;
using Vector3 = Eigen::Vector3d;

constexpr double kAzimuth = 35.0 * M_PI / 180.0;
constexpr double kElevation = 22.0 * M_PI / 180.0;
// Glyph sizes as fractions of the scene's extent (its largest 3D span), so
// that a picture reads the same at any realisation scale.
constexpr double kCylinderHalf = 0.035;
constexpr double kAxisHalf = 0.11;
constexpr double kSlotMargin = 0.06;
constexpr double kSliderHalf = 0.022;
// Joints of one leg closer than this (times the extent) are one glyph: the
// joints of an S, drawn as a ball.
constexpr double kSamePoint = 1e-6;
// Margins of the picture area (px): room for labels at the fitted points.
constexpr double kMarginX = 70.0;
constexpr double kMarginY = 36.0;
constexpr int kLabelFont = 13;
constexpr int kTitleFont = 17;
constexpr int kLineFont = 14;
constexpr int kLegendFont = 13;
// Average advance of DejaVu Sans per em: wide enough that estimated boxes
// contain the text.
constexpr double kCharWidth = 0.62;
constexpr const char* kBaseColour = "#8c8c8c";
constexpr const char* kPlatformColour = "#4a6fa5";

Point2 Project(const Vector3& p) {
  const double x1 = std::cos(kAzimuth) * p.x() - std::sin(kAzimuth) * p.y();
  const double y1 = std::sin(kAzimuth) * p.x() + std::cos(kAzimuth) * p.y();
  const double up = std::cos(kElevation) * p.z() + std::sin(kElevation) * y1;
  return {x1, -up};
}

// The projection then the fit: one affine map from the view plane to pixels.
struct Fit {
  double scale = 1.0;
  Point2 offset = Point2::Zero();
  Point2 operator()(const Vector3& p) const { return scale * Project(p) + offset; }
};

Fit FitTo(const std::vector<Vector3>& points, const Box& area) {
  Point2 lo = Point2::Constant(std::numeric_limits<double>::infinity());
  Point2 hi = -lo;
  for (const Vector3& p : points) {
    lo = lo.cwiseMin(Project(p));
    hi = hi.cwiseMax(Project(p));
  }
  const Point2 span = (hi - lo).cwiseMax(Point2::Constant(1e-9));
  const Point2 room = area.max - area.min;
  Fit fit;
  fit.scale = std::min(room.x() / span.x(), room.y() / span.y());
  fit.offset = 0.5 * (area.min + area.max) - fit.scale * 0.5 * (lo + hi);
  return fit;
}

double TextWidth(const std::string& text, int font) {
  // Count code points, not bytes (the POC text holds "∥" and "⊥").
  int chars = 0;
  for (unsigned char c : text) chars += (c & 0xC0) != 0x80;
  return kCharWidth * font * chars;
}

// Per-frame values of one joint, by frame.
struct JointTrack {
  int leg = 0;
  int joint = 0;
  JointType type = JointType::kRevolute;
  std::vector<Vector3> point, direction, slider;
};

std::vector<std::vector<JointTrack>> Tracks(const std::vector<MechanismGeometry>& frames) {
  std::vector<std::vector<JointTrack>> legs(frames.front().legs.size());
  for (std::size_t l = 0; l < legs.size(); ++l) {
    for (std::size_t j = 0; j < frames.front().legs[l].joints.size(); ++j) {
      JointTrack track;
      track.leg = static_cast<int>(l);
      track.joint = static_cast<int>(j);
      track.type = frames.front().legs[l].joints[j].type;
      for (const MechanismGeometry& frame : frames) {
        POCSYNTH_CHECK(frame.legs.size() == legs.size() &&
                       frame.legs[l].joints.size() == frames.front().legs[l].joints.size());
        const draw::PlacedJoint& joint = frame.legs[l].joints[j];
        track.point.push_back(joint.axis.point);
        track.direction.push_back(joint.axis.direction);
        track.slider.push_back(joint.slider);
      }
      legs[l].push_back(std::move(track));
    }
  }
  return legs;
}

// Range of the slider along the guide over the frames, for the slot.
std::pair<double, double> SlideRange(const JointTrack& track) {
  double lo = 0.0, hi = 0.0;
  for (std::size_t f = 0; f < track.point.size(); ++f) {
    const double s = (track.slider[f] - track.point[f]).dot(track.direction[f]);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return {lo, hi};
}

// Corners of a polygon in a fixed order: by angle around their centre in the
// first frame's picture, so that the outline does not cross itself.
std::vector<int> CornerOrder(const std::vector<Point2>& corners) {
  Point2 centre = Point2::Zero();
  for (const Point2& c : corners) centre += c / static_cast<double>(corners.size());
  std::vector<int> order(corners.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Point2 da = corners[a] - centre, db = corners[b] - centre;
    return std::atan2(da.y(), da.x()) < std::atan2(db.y(), db.x());
  });
  return order;
}

class Painter {
 public:
  Painter(const std::vector<MechanismGeometry>& frames, const DrawingOptions& options)
      : frames_(frames),
        tracks_(Tracks(frames)) {
    std::vector<Vector3> all;
    for (const auto& leg : tracks_) {
      for (const JointTrack& t : leg) {
        all.insert(all.end(), t.point.begin(), t.point.end());
        all.insert(all.end(), t.slider.begin(), t.slider.end());
      }
    }
    Vector3 lo = all.front(), hi = all.front();
    for (const Vector3& p : all) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    extent_ = std::max((hi - lo).maxCoeff(), 1e-6);
    // Fit the glyphs too (axis lines reach out of the joints' hull).
    std::vector<Vector3> reach = all;
    for (const auto& leg : tracks_) {
      for (const JointTrack& t : leg) {
        // The slot of a prismatic joint spans its slide range over the frames.
        const auto [lo, hi] = t.type == JointType::kRevolute
                                  ? std::pair<double, double>(0.0, 0.0)
                                  : SlideRange(t);
        for (std::size_t f = 0; f < t.point.size(); ++f) {
          const double half = t.type == JointType::kRevolute ? kAxisHalf : kSlotMargin;
          reach.push_back(t.point[f] + (hi + half * extent_) * t.direction[f]);
          reach.push_back(t.point[f] + (lo - half * extent_) * t.direction[f]);
        }
      }
    }
    area_ = {Point2(kMarginX, kMarginY),
             Point2(options.width - kMarginX, options.picture_height - kMarginY)};
    fit_ = FitTo(reach, area_);
  }

  int frames() const { return static_cast<int>(frames_.size()); }

  std::vector<Point2> Along(const std::vector<Vector3>& points) const {
    std::vector<Point2> out;
    for (const Vector3& p : points) out.push_back(fit_(p));
    return out;
  }

  std::vector<Point2> Offset(const JointTrack& t, double along) const {
    std::vector<Point2> out;
    for (int f = 0; f < frames(); ++f) out.push_back(fit_(t.point[f] + along * t.direction[f]));
    return out;
  }

  void Arrangement(SvgCanvas& canvas, bool platform) const {
    const int k = static_cast<int>(tracks_.size());
    if (k < 2) return;
    std::vector<std::vector<Point2>> corners(frames());
    for (int f = 0; f < frames(); ++f) {
      for (int l = 0; l < k; ++l) {
        const MechanismGeometry& g = frames_[f];
        corners[f].push_back(
            fit_(platform ? g.legs[l].platform_attachment : g.legs[l].base_attachment));
      }
    }
    const std::vector<int> order = CornerOrder(corners.front());
    for (auto& frame : corners) {
      std::vector<Point2> sorted;
      for (int i : order) sorted.push_back(frame[i]);
      frame = sorted;
    }
    const char* fill = platform ? kPlatformColour : kBaseColour;
    if (k == 2) {
      std::vector<Point2> a, b;
      for (const auto& frame : corners) {
        a.push_back(frame[0]);
        b.push_back(frame[1]);
      }
      canvas.Line(a, b, fmt::format("stroke=\"{}\" stroke-opacity=\"0.35\" stroke-width=\"14\" "
                                    "stroke-linecap=\"round\"", fill));
      return;
    }
    canvas.Polygon(corners, fmt::format("fill=\"{0}\" fill-opacity=\"0.22\" stroke=\"{0}\" "
                                        "stroke-opacity=\"0.8\" stroke-width=\"1.5\" "
                                        "stroke-linejoin=\"round\"",
                                        fill));
  }

  void Links(SvgCanvas& canvas) const {
    for (std::size_t l = 0; l < tracks_.size(); ++l) {
      const auto& leg = tracks_[l];
      for (std::size_t j = 0; j + 1 < leg.size(); ++j) {
        canvas.Line(Along(leg[j].slider), Along(leg[j + 1].point),
                    fmt::format("stroke=\"{}\" stroke-width=\"4\" stroke-linecap=\"round\"",
                                LegColour(static_cast<int>(l))));
      }
    }
  }

  void Joints(SvgCanvas& canvas) const {
    for (std::size_t l = 0; l < tracks_.size(); ++l) {
      const char* colour = LegColour(static_cast<int>(l));
      for (const JointTrack& t : tracks_[l]) {
        if (t.type == JointType::kRevolute) {
          canvas.Line(Offset(t, -kAxisHalf * extent_), Offset(t, kAxisHalf * extent_),
                      "stroke=\"#333333\" stroke-width=\"1\" stroke-dasharray=\"4 3\"");
          const auto a = Offset(t, -kCylinderHalf * extent_);
          const auto b = Offset(t, kCylinderHalf * extent_);
          canvas.Line(a, b, "stroke=\"#222222\" stroke-width=\"11\"");
          canvas.Line(a, b, fmt::format("stroke=\"{}\" stroke-width=\"8\"", colour));
          canvas.Line(a, b, "stroke=\"#ffffff\" stroke-opacity=\"0.45\" stroke-width=\"2\"");
        } else {
          const auto [lo, hi] = SlideRange(t);
          const auto a = Offset(t, lo - kSlotMargin * extent_);
          const auto b = Offset(t, hi + kSlotMargin * extent_);
          canvas.Line(a, b, "stroke=\"#222222\" stroke-width=\"9\" stroke-linecap=\"square\"");
          canvas.Line(a, b, "stroke=\"#ffffff\" stroke-width=\"4\" stroke-linecap=\"square\"");
          std::vector<Point2> s0, s1;
          for (int f = 0; f < frames(); ++f) {
            s0.push_back(fit_(t.slider[f] - kSliderHalf * extent_ * t.direction[f]));
            s1.push_back(fit_(t.slider[f] + kSliderHalf * extent_ * t.direction[f]));
          }
          canvas.Line(s0, s1, "stroke=\"#222222\" stroke-width=\"15\"");
          canvas.Line(s0, s1, fmt::format("stroke=\"{}\" stroke-width=\"12\"", colour));
        }
      }
      // Joints that share one point (an S) as a ball on top of their axes.
      for (const auto& group : Groups(tracks_[l])) {
        if (group.size() < 2) continue;
        canvas.Circle(Along(tracks_[l][group.front()].point), 7.0,
                      fmt::format("fill=\"{}\" stroke=\"#222222\" stroke-width=\"1.5\"", colour));
      }
    }
  }

  // Consecutive joints of a leg at one point, as index runs.
  std::vector<std::vector<int>> Groups(const std::vector<JointTrack>& leg) const {
    std::vector<std::vector<int>> groups;
    for (int j = 0; j < static_cast<int>(leg.size()); ++j) {
      if (!groups.empty() && leg[j].type == JointType::kRevolute &&
          leg[groups.back().back()].type == JointType::kRevolute &&
          (leg[j].point.front() - leg[groups.back().back()].point.front()).norm() <
              kSamePoint * extent_) {
        groups.back().push_back(j);
      } else {
        groups.push_back({j});
      }
    }
    return groups;
  }

  // Boxes along the joint glyphs and the links (first frame), so that labels
  // sit beside them rather than on them.
  std::vector<Box> KeepOut() const {
    std::vector<Box> boxes;
    const auto along = [&](const Point2& a, const Point2& b, double half) {
      const int n = 1 + static_cast<int>((b - a).norm() / (2.0 * half));
      for (int i = 0; i <= n; ++i) {
        const Point2 c = a + (b - a) * (static_cast<double>(i) / n);
        boxes.push_back({c - Point2(half, half), c + Point2(half, half)});
      }
    };
    for (const auto& leg : tracks_) {
      for (std::size_t j = 0; j < leg.size(); ++j) {
        const JointTrack& t = leg[j];
        const double half = t.type == JointType::kRevolute ? kCylinderHalf : kSlotMargin;
        along(fit_(t.point[0] - half * extent_ * t.direction[0]),
              fit_(t.point[0] + half * extent_ * t.direction[0]), 5.0);
        if (j + 1 < leg.size()) along(fit_(t.slider[0]), fit_(leg[j + 1].point[0]), 2.0);
      }
    }
    return boxes;
  }

  void Labels(SvgCanvas& canvas) const {
    struct Pending {
      std::vector<Point2> anchor;
      std::string text;
    };
    std::vector<Pending> pending;
    std::vector<LabelRequest> requests;
    for (std::size_t l = 0; l < tracks_.size(); ++l) {
      for (const auto& group : Groups(tracks_[l])) {
        std::string text = fmt::format("L{}.J{}", l + 1, group.front() + 1);
        if (group.size() > 1) text += fmt::format("-J{}", group.back() + 1);
        const JointTrack& t = tracks_[l][group.front()];
        pending.push_back({Along(t.point), text});
        requests.push_back({fit_(t.point.front()),
                            Point2(TextWidth(text, kLabelFont), kLabelFont + 2.0)});
      }
    }
    const std::vector<Box> boxes = PlaceLabels(requests, KeepOut(), area_);
    for (std::size_t i = 0; i < pending.size(); ++i) {
      // The label keeps its offset from the joint while the joint moves.
      const Point2 offset =
          Point2(boxes[i].min.x(), boxes[i].max.y() - 3.0) - pending[i].anchor.front();
      std::vector<Point2> at;
      for (const Point2& a : pending[i].anchor) at.push_back(a + offset);
      canvas.Text(at, pending[i].text,
                  fmt::format("font-size=\"{}\" font-weight=\"bold\" fill=\"#111111\" "
                              "stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\"",
                              kLabelFont));
    }
  }

 private:
  const std::vector<MechanismGeometry>& frames_;
  std::vector<std::vector<JointTrack>> tracks_;
  double extent_ = 1.0;
  Box area_;
  Fit fit_;
};

// Splits a caption line that is too wide at " + " or ", " boundaries.
std::vector<std::string> Wrap(const std::string& line, int font, double width) {
  if (TextWidth(line, font) <= width) return {line};
  std::vector<std::string> out;
  std::string current;
  std::size_t start = 0;
  while (start < line.size()) {
    std::size_t cut = line.find_first_of("+,;", start);
    std::string piece = line.substr(start, cut == std::string::npos ? std::string::npos
                                                                     : cut + 1 - start);
    start = cut == std::string::npos ? line.size() : cut + 1;
    if (!current.empty() && TextWidth(current + piece, font) > width) {
      out.push_back(current);
      current = "    ";
      while (!piece.empty() && piece.front() == ' ') piece.erase(0, 1);
    }
    current += piece;
  }
  if (!current.empty()) out.push_back(current);
  return out;
}

}  // namespace

const char* LegColour(int leg) {
  static constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73",
                                             "#CC79A7", "#E69F00", "#56B4E9"};
  return kColours[leg % 6];
}

Drawing DrawMechanism(const std::vector<MechanismGeometry>& frames, const Caption& caption,
                      const DrawingOptions& options) {
  POCSYNTH_CHECK(!frames.empty() && !frames.front().legs.empty());
  const double text_width = options.width - 40.0;
  std::vector<std::string> lines;
  for (const std::string& line : caption.lines) {
    for (std::string& piece : Wrap(line, kLineFont, text_width)) lines.push_back(piece);
  }
  // Legend entries flow in rows: the legs, then base and platform (-1, -2).
  std::vector<std::vector<std::pair<int, std::string>>> legend_rows(1);
  double row_width = 0.0;
  std::vector<std::pair<int, std::string>> entries;
  for (std::size_t l = 0; l < caption.legs.size(); ++l) {
    entries.push_back({static_cast<int>(l), fmt::format("L{} {}", l + 1, caption.legs[l])});
  }
  if (frames.front().legs.size() > 1) {
    entries.push_back({-1, "base"});
    entries.push_back({-2, "platform"});
  }
  for (const auto& [index, text] : entries) {
    const double w = 22.0 + TextWidth(text, kLegendFont) + 18.0;
    if (row_width + w > text_width && !legend_rows.back().empty()) {
      legend_rows.emplace_back();
      row_width = 0.0;
    }
    legend_rows.back().push_back({index, text});
    row_width += w;
  }
  const int caption_height = 18 + (kTitleFont + 8) + static_cast<int>(lines.size()) * (kLineFont + 6) +
                             static_cast<int>(legend_rows.size()) * (kLegendFont + 9) + 8;
  const int height = options.picture_height + caption_height;
  SvgCanvas canvas(options.width, height, static_cast<int>(frames.size()),
                   options.seconds_per_frame);
  const Painter painter(frames, options);
  painter.Arrangement(canvas, /*platform=*/false);
  painter.Links(canvas);
  painter.Arrangement(canvas, /*platform=*/true);
  painter.Joints(canvas);
  painter.Labels(canvas);

  // The caption band: a rule, the title, the lines, the legend.
  double y = options.picture_height + 4.0;
  std::string markup = fmt::format(
      "<rect x=\"0\" y=\"{0}\" width=\"{1}\" height=\"{2}\" fill=\"#f4f4f4\"/>\n"
      "<line x1=\"0\" y1=\"{0}\" x2=\"{1}\" y2=\"{0}\" stroke=\"#bbbbbb\"/>\n",
      options.picture_height, options.width, caption_height);
  y += 10.0 + kTitleFont;
  markup += fmt::format("<text x=\"20\" y=\"{:.0f}\" font-size=\"{}\" font-weight=\"bold\" "
                        "fill=\"#111111\">{}</text>\n",
                        y, kTitleFont, XmlEscape(caption.title));
  y += 8.0;
  for (const std::string& line : lines) {
    y += kLineFont + 6.0;
    markup += fmt::format("<text x=\"20\" y=\"{:.0f}\" font-size=\"{}\" fill=\"#222222\" "
                          "xml:space=\"preserve\">{}</text>\n",
                          y, kLineFont, XmlEscape(line));
  }
  for (const auto& row : legend_rows) {
    y += kLegendFont + 9.0;
    double x = 20.0;
    for (const auto& [leg, text] : row) {
      const char* swatch = leg >= 0 ? LegColour(leg) : leg == -1 ? kBaseColour : kPlatformColour;
      markup += fmt::format("<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"14\" height=\"14\" "
                            "fill=\"{}\" fill-opacity=\"{}\"/><text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"{}\" "
                            "fill=\"#222222\">{}</text>\n",
                            x, y - 12.0, swatch, leg >= 0 ? "1" : "0.5", x + 20.0, y,
                            kLegendFont,
                            XmlEscape(text));
      x += 22.0 + TextWidth(text, kLegendFont) + 18.0;
    }
  }
  canvas.Raw(markup);
  return {canvas.Document(), canvas.animated()};
}

}  // namespace pocsynth::draw
