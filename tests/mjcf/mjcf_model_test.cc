// MJCF export of the 27 literature mechanisms, loaded by MuJoCo itself: its
// mobility (joint DOF less the rank of the weld rows of the constraint
// Jacobian) is the published DOF, planar and spherical mechanisms included.
#include "mjcf/mjcf_model.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/SVD>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "draw/mechanism_geometry.h"
#include "engine/notation/mechanism_json.h"
#include "engine/analysis/actuation.h"
#include "engine/poc/mobility.h"

#ifdef POCSYNTH_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace pocsynth::mjcf {
namespace {

// Relative rank cut for MuJoCo's equality Jacobian: its rows are unit scale
// (unit directions, points in a unit box; the weld's rotation rows are the
// angular velocity difference), so round-off sits near 1e-15 and genuine
// singular values, kept off special positions by the realisation (1e-4
// apart), far above 1e-9: the screw check's kRankTolerance, for the same
// reason.
constexpr double kMujocoRankTolerance = 1e-9;

// Largest loop-closure error (weld rows' efc_pos, realisation units or rad)
// in kFallSteps of free fall. MuJoCo's equality constraints are soft; the
// exported welds are stiff (time constant 2 ms). A model whose loops do not
// hold drifts by the fall itself (g t^2 / 2 = 0.2 units in 0.2 s). Longer
// falls fold an unactuated 3-RPS or 6-UPS of the presentation realisation
// through singular poses, where no soft weld holds (0.18 after 0.5 s).
constexpr double kLoopGap = 0.02;
constexpr int kFallSteps = 200;  // of 1 ms

struct Reference {
  std::string name;
  std::string json;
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
    refs.push_back({entry["name"], file.dump(), entry["dof"]});
  }
  return refs;
}

// The realisation `export --mjcf` writes: the presentation one where it
// moves as the generic one does (draw::DisplayGeometry).
engine::Realisation Shown(const engine::Mechanism& m) {
  return draw::DisplayGeometry(m, engine::GeometryChoice::kPresentation).realisation;
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class MjcfReference : public ::testing::TestWithParam<Reference> {};

TEST_P(MjcfReference, OneBodyAndJointPerJointAndOneWeldPerExtraLeg) {
  const engine::Mechanism m(engine::ParseMechanismJson(GetParam().json, GetParam().name));
  const std::string xml = MjcfModel(m, Shown(m));
  EXPECT_EQ(Count(xml, "<joint name="), m.total_joints());
  EXPECT_EQ(Count(xml, "type=\"hinge\"") + Count(xml, "type=\"slide\""), m.total_joints());
  EXPECT_EQ(Count(xml, "<weld "), m.leg_count() - 1);
  EXPECT_EQ(Count(xml, "<body name=\"platform\""), 1);
  // No scheme given: no actuator, and the file says so.
  EXPECT_EQ(Count(xml, "<motor "), 0);
  EXPECT_NE(xml.find("No actuators"), std::string::npos);
}

// Every joint's position and axis is written so that it reads back to the
// same double (issue 26: a 9-digit rounding moved an overconstrained model's
// axes enough to give it a false DOF in a 1e-9 rank test).
TEST_P(MjcfReference, JointsReadBackToTheSameDoubles) {
  const engine::Mechanism m(engine::ParseMechanismJson(GetParam().json, GetParam().name));
  const engine::Realisation shown = Shown(m);
  const std::string xml = MjcfModel(m, shown, MjcfOptions{});
  const draw::MechanismGeometry home = draw::PlaceAt(m, shown);
  for (const draw::PlacedLeg& leg : home.legs) {
    for (const draw::PlacedJoint& joint : leg.joints) {
      const std::string key = "<joint name=\"" + JointName(joint.ref) + "\"";
      const std::size_t at = xml.find(key);
      ASSERT_NE(at, std::string::npos) << key;
      const std::size_t pos = xml.find("pos=\"", at) + 5;
      std::istringstream numbers(xml.substr(pos, xml.find('"', pos) - pos));
      Eigen::Vector3d read;
      numbers >> read.x() >> read.y() >> read.z();
      EXPECT_EQ(read, joint.axis.point) << key;  // exactly, not to a tolerance
    }
  }
}

TEST_P(MjcfReference, MotorsDriveTheBestActuationScheme) {
  const engine::Mechanism m(engine::ParseMechanismJson(GetParam().json, GetParam().name));
  const engine::Realisation generic = engine::RealiseGeometry(m, engine::kDefaultPocSeed);
  const engine::PocResult poc = engine::AnalyzePoc(m, generic, false);
  const engine::ActuationSchemes schemes = engine::ActuationAnalysis(m, generic, poc).Schemes(1);
  if (schemes.schemes.empty()) GTEST_SKIP() << "no valid actuation scheme";
  MjcfOptions options;
  options.actuated = schemes.schemes.front();
  const std::string xml = MjcfModel(m, Shown(m), options);
  // One motor per platform DOF, each on a joint of the model.
  EXPECT_EQ(Count(xml, "<motor "), poc.t + poc.r);
  for (const engine::JointRef& ref : options.actuated) {
    EXPECT_NE(xml.find("joint=\"" + ref.ToString()), std::string::npos) << ref.ToString();
  }
#ifdef POCSYNTH_HAVE_MUJOCO
  const std::string path = ::testing::TempDir() + "pocsynth_mjcf_motors_" +
                           std::to_string(::getpid()) + "_" +
                           std::to_string(std::hash<std::string>{}(GetParam().name)) + ".xml";
  std::ofstream(path) << xml;
  char error[1000] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  std::remove(path.c_str());
  ASSERT_NE(model, nullptr) << error;
  EXPECT_EQ(model->nu, poc.t + poc.r);
  mj_deleteModel(model);
#endif
}

TEST_P(MjcfReference, MujocoMobilityIsThePublishedDof) {
#ifndef POCSYNTH_HAVE_MUJOCO
  GTEST_SKIP() << "MuJoCo (libmujoco-dev) not found at configure time";
#else
  const engine::Mechanism m(engine::ParseMechanismJson(GetParam().json, GetParam().name));
  const std::string path = ::testing::TempDir() + "pocsynth_mjcf_" + std::to_string(::getpid()) +
                           "_" + std::to_string(std::hash<std::string>{}(GetParam().name)) +
                           ".xml";
  {
    std::ofstream out(path);
    out << MjcfModel(m, Shown(m));
  }
  char error[1000] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  std::remove(path.c_str());
  ASSERT_NE(model, nullptr) << error;
  mjData* data = mj_makeData(model);
  mj_forward(model, data);
  EXPECT_EQ(model->nv, m.total_joints());
  EXPECT_EQ(model->neq, m.leg_count() - 1);
  std::vector<int> rows;
  for (int i = 0; i < data->nefc; ++i) {
    if (data->efc_type[i] == mjCNSTR_EQUALITY) rows.push_back(i);
  }
  EXPECT_EQ(static_cast<int>(rows.size()), 6 * (m.leg_count() - 1));  // welds: 6 rows each
  Eigen::MatrixXd jacobian(rows.size(), model->nv);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (int j = 0; j < model->nv; ++j) jacobian(i, j) = data->efc_J[rows[i] * model->nv + j];
  }
  int rank = 0;
  if (!rows.empty()) {
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(jacobian).singularValues();
    while (rank < s.size() && s(rank) > kMujocoRankTolerance * std::max(1.0, s(0))) ++rank;
  }
  EXPECT_EQ(model->nv - rank, GetParam().dof) << GetParam().name;
  // It simulates: a fall under gravity keeps the loops closed (within
  // kLoopGap: soft constraints) and every joint value finite.
  double gap = 0.0;
  for (int step = 0; step < kFallSteps; ++step) {
    mj_step(model, data);
    for (int i = 0; i < data->nefc; ++i) {
      if (data->efc_type[i] == mjCNSTR_EQUALITY) gap = std::max(gap, std::abs(data->efc_pos[i]));
    }
  }
  EXPECT_LT(gap, kLoopGap) << GetParam().name;
  for (int i = 0; i < model->nq; ++i) EXPECT_TRUE(std::isfinite(data->qpos[i]));
  mj_deleteData(data);
  mj_deleteModel(model);
#endif
}

INSTANTIATE_TEST_SUITE_P(Literature, MjcfReference, ::testing::ValuesIn(LoadReferences()),
                         [](const ::testing::TestParamInfo<Reference>& info) {
                           std::string name;
                           for (char c : info.param.name) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name + "_" + std::to_string(info.index);
                         });

}  // namespace
}  // namespace pocsynth::mjcf
