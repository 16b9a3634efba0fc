// MJCF export of every mechanism file of examples/ (the 28 literature
// mechanisms, and two files of the same mechanisms), loaded by MuJoCo
// itself: its mobility (joint DOF less the rank of the weld rows of the
// constraint Jacobian) is the published DOF, planar and spherical mechanisms
// included.
#include "mjcf/mjcf_model.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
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

const std::string kExamples = std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples";

nlohmann::json Load(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// What makes two mechanism files the same mechanism: their legs (count 1
// where none is given) and arrangements (general where none is given).
nlohmann::json MechanismOfFile(const nlohmann::json& file) {
  nlohmann::json legs = nlohmann::json::array();
  for (const auto& leg : file["legs"]) {
    legs.push_back({{"chain", leg["chain"]}, {"count", leg.value("count", 1)}});
  }
  return {{"legs", legs},
          {"base", file.value("base", nlohmann::json("general"))},
          {"platform", file.value("platform", nlohmann::json("general"))}};
}

// Every mechanism file of examples/ (what a user exports), with its
// published DOF (examples/published.json, whose sources examples_test ties
// to tests/data/reference_mechanisms.json); a file that published.json
// does not list must be the same mechanism as one it lists.
std::vector<Reference> LoadReferences() {
  const auto published = Load(kExamples + "/published.json");
  std::map<std::string, int> dof_of_file;
  std::vector<std::pair<nlohmann::json, int>> dof_of_mechanism;
  for (const auto& entry : published) {
    const std::string file = entry["file"];
    dof_of_file[file] = entry["dof"];
    dof_of_mechanism.push_back({MechanismOfFile(Load(kExamples + "/" + file)), entry["dof"]});
  }
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".json" && name != "published.json") files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  std::vector<Reference> refs;
  for (const std::string& file : files) {
    const auto doc = Load(kExamples + "/" + file);
    int dof = -1;
    if (dof_of_file.count(file) != 0) {
      dof = dof_of_file[file];
    } else {
      for (const auto& [mechanism, published_dof] : dof_of_mechanism) {
        if (mechanism == MechanismOfFile(doc)) dof = published_dof;
      }
    }
    refs.push_back({file, doc.dump(), dof});
  }
  return refs;
}

TEST(MjcfExamples, EveryExampleFileHasItsPublishedDof) {
  const std::vector<Reference> refs = LoadReferences();
  EXPECT_GE(refs.size(), 30u);  // the 28 published mechanisms, and two copies
  for (const Reference& ref : refs) EXPECT_GE(ref.dof, 0) << ref.name << ": not in published.json";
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
      const auto read = [&](const std::string& attribute) {
        const std::size_t from = xml.find(attribute + "=\"", at) + attribute.size() + 2;
        std::istringstream numbers(xml.substr(from, xml.find('"', from) - from));
        Eigen::Vector3d value;
        numbers >> value.x() >> value.y() >> value.z();
        return value;
      };
      EXPECT_EQ(read("pos"), joint.axis.point) << key;  // exactly, not to a tolerance
      EXPECT_EQ(read("axis"), joint.axis.direction) << key;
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
