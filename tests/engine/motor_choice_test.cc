// The engineers' choice of motors (engine/analysis/motor_choice.h) on the
// literature's built schemes: each mechanism of examples/ below is built
// with the motors named here (the sources are examples/published.json's).
#include "engine/analysis/motor_choice.h"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "engine/analysis/mechanism_analysis.h"
#include "engine/notation/mechanism_json.h"

namespace pocsynth::engine {
namespace {

const std::string kExamples = std::string(POCSYNTH_TEST_DATA_DIR) + "/../../examples";

struct Built {
  const char* file;
  const char* motors;  ///< DrivenJointsText of the built scheme
  MotorRule rule;
};

TEST(MotorChoice, IsTheSchemeTheLiteratureBuilds) {
  const Built built[] = {
      // The P of every leg: the leg lengths.
      {"3-rps-hunt.json", "L1.J2,L2.J2,L3.J2", MotorRule::kLinear},
      {"tsai-3-upu-translational.json", "L1.J3,L2.J3,L3.J3", MotorRule::kLinear},
      {"gough-stewart-platform-6-ups.json", "L1.J3,L2.J3,L3.J3,L4.J3,L5.J3,L6.J3",
       MotorRule::kLinear},
      // The three UPS legs' P, not the central UP leg's.
      {"tricept-3-ups-up.json", "L1.J3,L2.J3,L3.J3", MotorRule::kLinear},
      // The two UPR legs' P and the SPR leg's.
      {"exechon-2-upr-spr.json", "L1.J3,L2.J3,L3.J4", MotorRule::kLinear},
      // The P on the base (the vertical guides).
      {"3-prs-vertical-guides.json", "L1.J1,L2.J1,L3.J1", MotorRule::kLinear},
      // No P: the base R.
      {"planar-3-rrr.json", "L1.J1,L2.J1,L3.J1", MotorRule::kBase},
      {"spherical-3-rrr.json", "L1.J1,L2.J1,L3.J1", MotorRule::kBase},
  };
  for (const Built& b : built) {
    const Mechanism m(ReadMechanismFile(kExamples + "/" + b.file));
    AnalysisOptions options;
    options.numeric_check = RunWhen::kNever;
    options.actuation = RunWhen::kNever;
    options.degeneracy = RunWhen::kNever;
    const MechanismAnalysis a = AnalyseMechanism(m, options);
    const ActuationAnalysis actuation(m, a.geometry, a.poc);
    const std::optional<MotorChoice> choice = ChooseMotors(m, actuation);
    ASSERT_TRUE(choice.has_value()) << b.file;
    EXPECT_EQ(DrivenJointsText(choice->joints), b.motors) << b.file;
    EXPECT_EQ(choice->rule, b.rule) << b.file;
    EXPECT_GT(choice->conditioning, 0.0) << b.file;
    EXPECT_LE(choice->conditioning, 1.0) << b.file;
  }
}

TEST(MotorChoice, ConditioningIsPositiveExactlyForValidSchemes) {
  // Every set of three joints of the seed paper's 3-RRC (3T, 12 joints; the
  // three parallel R of a leg cannot all be driven): the valid ones drive
  // the platform (conditioning in (0, 1]), the others get 0.
  const Mechanism m(ReadMechanismFile(kExamples + "/3-rrc-translational-seed-paper.json"));
  const MechanismAnalysis a = AnalyseMechanism(m, AnalysisOptions{});
  const ActuationAnalysis actuation(m, a.geometry, a.poc);
  std::vector<JointRef> all;
  for (int l = 0; l < m.leg_count(); ++l) {
    for (int j = 0; j < m.joint_count(l); ++j) all.push_back({l, j});
  }
  int valid = 0;
  int invalid = 0;
  for (std::size_t x = 0; x < all.size(); ++x) {
    for (std::size_t y = x + 1; y < all.size(); ++y) {
      for (std::size_t z = y + 1; z < all.size(); ++z) {
        const DrivenJoints joints = {all[x], all[y], all[z]};
        const double c = actuation.Conditioning(joints);
        if (actuation.Check(joints).valid) {
          ++valid;
          EXPECT_GT(c, 0.0) << DrivenJointsText(joints);
          EXPECT_LE(c, 1.0) << DrivenJointsText(joints);
        } else {
          ++invalid;
          EXPECT_EQ(c, 0.0) << DrivenJointsText(joints);
        }
      }
    }
  }
  EXPECT_GT(valid, 0);
  EXPECT_GT(invalid, 0);
  // Fewer motors than the DOF never drive it.
  EXPECT_EQ(actuation.Conditioning({all[0], all[1]}), 0.0);
  std::printf("3-RRC: %d valid, %d invalid sets of three joints\n", valid, invalid);
}

}  // namespace
}  // namespace pocsynth::engine
