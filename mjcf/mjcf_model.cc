// MJCF text with fmt: nested bodies per leg, welds closing the loops.
#include "mjcf/mjcf_model.h"

#include <fmt/format.h>

#include "draw/mechanism_drawing.h"
#include "draw/mechanism_geometry.h"
#include "draw/svg_canvas.h"

namespace pocsynth::mjcf {

namespace {

using engine::JointType;
using Vector3 = Eigen::Vector3d;

// Geom sizes in realisation units (points in a box of size ~1): thin enough
// to see the joints apart, heavy enough for MuJoCo's positive-mass check.
constexpr double kLinkRadius = 0.012;
constexpr double kJointRadius = 0.025;
constexpr double kAxisHalf = 0.04;
constexpr double kGuideHalf = 0.12;
// Shorter segments get no capsule (MuJoCo refuses a zero-length fromto).
constexpr double kMinSegment = 1e-6;

// The shortest text that reads back to the same double: a 9-digit rounding
// moved an overconstrained model's axes enough that its smallest constraint
// singular value came out 1.5e-10, and a 1e-9 rank test found a false DOF.
std::string V(const Vector3& v) { return fmt::format("{} {} {}", v.x(), v.y(), v.z()); }

std::string Rgba(int leg) {
  // The drawing's leg colour, "#RRGGBB" to MJCF's "r g b a".
  const std::string hex = draw::LegColour(leg);
  const auto c = [&](int i) { return std::stoi(hex.substr(1 + 2 * i, 2), nullptr, 16) / 255.0; };
  return fmt::format("{:.3f} {:.3f} {:.3f} 1", c(0), c(1), c(2));
}

std::string Capsule(const Vector3& a, const Vector3& b, double radius, const std::string& rgba) {
  if ((a - b).norm() < kMinSegment) return {};
  return fmt::format("<geom type=\"capsule\" fromto=\"{} {}\" size=\"{:.4g}\" rgba=\"{}\"/>", V(a),
                     V(b), radius, rgba);
}

}  // namespace

std::string JointName(const engine::JointRef& ref) { return ref.ToString(); }

std::string BodyName(const engine::JointRef& ref) {
  return fmt::format("L{}.B{}", ref.leg + 1, ref.joint + 1);
}

namespace {

std::string Header(const engine::Realisation& realisation, const MjcfOptions& options) {
  const std::string realised =
      options.presentation
          ? std::string("the presentation realisation (equal legs at equal angles about z)")
          : fmt::format("the generic realisation (seed {})", realisation.seed);
  return fmt::format(
      "<!-- pocsynth export --mjcf: {} at its own pose. -->\n"
      "<mujoco model=\"{}\">\n"
      "  <compiler angle=\"radian\"/>\n"
      // Dense Jacobians: efc_J is nefc x nv, as the mobility test reads it.
      "  <option timestep=\"0.001\" jacobian=\"dense\"/>\n"
      // Links of a closed chain pass through each other in a schematic
      // model; contacts would only add spurious constraints.
      "  <default><geom contype=\"0\" conaffinity=\"0\" density=\"1000\"/>"
      "<joint damping=\"0.05\"/>"
      // Stiff welds: a time constant of two steps (MuJoCo's stable limit)
      // and a high impedance, so that the loops stay closed while it moves.
      "<equality solref=\"0.002 1\" solimp=\"0.99 0.999 0.001\"/></default>\n"
      "  <worldbody>\n"
      "    <light pos=\"0 0 3\" dir=\"0 0 -1\"/>\n",
      realised, draw::XmlEscape(options.model_name));
}

// One joint's body (left open), with its guide, axis and link to the next.
void AddJointBody(const draw::PlacedLeg& leg, std::size_t j, const std::string& rgba,
                  std::string& indent, std::string& xml) {
  const draw::PlacedJoint& joint = leg.joints[j];
  if (joint.type == JointType::kPrismatic) {
    // The guide belongs to the body before the slide.
    xml += indent + Capsule(joint.axis.point - kGuideHalf * joint.axis.direction,
                            joint.axis.point + kGuideHalf * joint.axis.direction,
                            0.6 * kLinkRadius, "0.3 0.3 0.3 1") + "\n";
  }
  xml += fmt::format("{}<body name=\"{}\">\n", indent, BodyName(joint.ref));
  indent += "  ";
  xml += fmt::format("{}<joint name=\"{}\" type=\"{}\" pos=\"{}\" axis=\"{}\"/>\n", indent,
                     JointName(joint.ref), joint.type == JointType::kRevolute ? "hinge" : "slide",
                     V(joint.axis.point), V(joint.axis.direction));
  if (joint.type == JointType::kRevolute) {
    xml += fmt::format(
        "{}<geom type=\"cylinder\" fromto=\"{} {}\" size=\"{:.4g}\" rgba=\"{}\"/>\n", indent,
        V(joint.axis.point - kAxisHalf * joint.axis.direction),
        V(joint.axis.point + kAxisHalf * joint.axis.direction), kJointRadius, rgba);
  } else {
    xml += fmt::format("{}<geom type=\"sphere\" pos=\"{}\" size=\"{:.4g}\" rgba=\"{}\"/>\n",
                       indent, V(joint.slider), kJointRadius, rgba);
  }
  if (j + 1 < leg.joints.size()) {
    const std::string link = Capsule(joint.slider, leg.joints[j + 1].axis.point, kLinkRadius, rgba);
    if (!link.empty()) xml += indent + link + "\n";
  }
}

// The platform rides on leg 1: a body without joints, its outline through
// the legs' attachment points.
void AddPlatform(const draw::MechanismGeometry& home, const std::string& indent,
                 std::string& xml) {
  const int k = static_cast<int>(home.legs.size());
  xml += indent + "<body name=\"platform\">\n";
  for (int a = 0; a < k; ++a) {
    const Vector3& p = home.legs[a].platform_attachment;
    xml += fmt::format("{}  <geom type=\"sphere\" pos=\"{}\" size=\"{:.4g}\" "
                       "rgba=\"0.29 0.44 0.65 1\"/>\n",
                       indent, V(p), 1.2 * kJointRadius);
    if (k > 1 && (k > 2 || a == 0)) {
      const std::string edge = Capsule(p, home.legs[(a + 1) % k].platform_attachment,
                                       1.5 * kLinkRadius, "0.29 0.44 0.65 0.6");
      if (!edge.empty()) xml += indent + "  " + edge + "\n";
    }
  }
  xml += indent + "</body>\n";
}

// weld, not connect: a loop closure fixes the whole pose of the leg's end on
// the platform (six rows, g_1 = g_l); connect would fix a point only and
// leave the end free to turn, as if a spherical joint were added. Redundant
// rows (planar and spherical mechanisms) are harmless: the mobility is joint
// DOF less their rank. relpose: the identity, every body frame being the
// world frame at this pose.
std::string Welds(const engine::Mechanism& mechanism) {
  const int k = mechanism.leg_count();
  if (k < 2) return {};
  std::string xml = "  <equality>\n";
  for (int l = 1; l < k; ++l) {
    const engine::JointRef end{l, mechanism.joint_count(l) - 1};
    xml += fmt::format("    <weld name=\"close.L{}\" body1=\"platform\" body2=\"{}\" "
                       "relpose=\"0 0 0 1 0 0 0\"/>\n",
                       l + 1, BodyName(end));
  }
  return xml + "  </equality>\n";
}

std::string Actuators(const MjcfOptions& options) {
  if (options.actuated.empty()) {
    return "  <!-- No actuators: no valid actuation scheme was given (a rigid or non-regular\n"
           "       mechanism, or none of its joint sets controls the platform). -->\n";
  }
  std::string xml = "  <actuator>\n";
  for (const engine::JointRef& ref : options.actuated) {
    xml += fmt::format("    <motor name=\"drive.{0}\" joint=\"{0}\" gear=\"1\"/>\n",
                       JointName(ref));
  }
  return xml + "  </actuator>\n";
}

}  // namespace

std::string MjcfModel(const engine::Mechanism& mechanism, const engine::Realisation& realisation,
                      const MjcfOptions& options) {
  const draw::MechanismGeometry home = draw::PlaceAt(mechanism, realisation);
  std::string xml = Header(realisation, options);
  for (int l = 0; l < mechanism.leg_count(); ++l) {
    const draw::PlacedLeg& leg = home.legs[l];
    const std::string rgba = Rgba(l);
    std::string indent = "    ";
    std::string closing;
    for (std::size_t j = 0; j < leg.joints.size(); ++j) {
      AddJointBody(leg, j, rgba, indent, xml);
      closing = indent.substr(2) + "</body>\n" + closing;
    }
    if (l == 0) AddPlatform(home, indent, xml);
    xml += closing;
  }
  xml += "  </worldbody>\n";
  xml += Welds(mechanism);
  xml += Actuators(options);
  return xml + "</mujoco>\n";
}

}  // namespace pocsynth::mjcf
