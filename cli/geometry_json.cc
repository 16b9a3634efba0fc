// Printing of a placed realisation; the placement is draw/mechanism_geometry.
#include "cli/geometry_json.h"

namespace pocsynth::cli {

namespace {

nlohmann::json Vector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

nlohmann::json GeometryJson(const engine::Mechanism& mechanism,
                            const engine::Realisation& realisation) {
  const draw::MechanismGeometry geometry = draw::PlaceAt(mechanism, realisation);
  nlohmann::json joints = nlohmann::json::array();
  nlohmann::json base = nlohmann::json::array();
  nlohmann::json platform = nlohmann::json::array();
  for (std::size_t l = 0; l < geometry.legs.size(); ++l) {
    const draw::PlacedLeg& leg = geometry.legs[l];
    for (const draw::PlacedJoint& joint : leg.joints) {
      joints.push_back({{"joint", joint.ref.ToString()},
                        {"type", std::string(1, engine::JointLetter(joint.type))},
                        {"point", Vector(joint.axis.point)},
                        {"direction", Vector(joint.axis.direction)}});
    }
    base.push_back({{"leg", l + 1}, {"point", Vector(leg.base_attachment)}});
    platform.push_back({{"leg", l + 1}, {"point", Vector(leg.platform_attachment)}});
  }
  return {{"frame", "base"},
          {"seed", geometry.seed},
          {"joints", joints},
          {"base", base},
          {"platform", platform}};
}

}  // namespace pocsynth::cli
