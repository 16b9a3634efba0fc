// The animation walk: a closed, rigid-platform motion for mobile mechanisms,
// none for rigid ones, and the declared operation mode kept.
#include "engine/joint_path.h"

#include <gtest/gtest.h>

#include "engine/mechanism_geometry.h"
#include "engine/mechanism_json.h"

namespace pocsynth::engine {
namespace {

// Platform distances after the walk: the closure tolerance (1e-10) carried
// through a few joint compositions at unit scale.
constexpr double kRigid = 1e-8;

std::vector<MechanismGeometry> Walk(const Mechanism& m, int poses) {
  const Realisation display = DisplayRealisation(m);
  const JointPath path = SampleJointPath(m, display, poses, 0.04, 7);
  std::vector<MechanismGeometry> out;
  for (const Eigen::VectorXd& q : path.poses) out.push_back(PlaceAt(m, display, q));
  return out;
}

TEST(JointPath, PlatformMovesAsOneRigidBody) {
  const Mechanism m(SpecFromTexts({"R_|_P-S", "R_|_P-S", "R_|_P-S"}, "general", "general"));
  const auto frames = Walk(m, 12);
  ASSERT_EQ(frames.size(), 12u);
  double moved = 0.0;
  for (const MechanismGeometry& frame : frames) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_LT((frame.legs[a].base_attachment - frames[0].legs[a].base_attachment).norm(),
                kRigid);
      moved = std::max(moved, (frame.legs[a].platform_attachment -
                               frames[0].legs[a].platform_attachment).norm());
      for (int b = a + 1; b < 3; ++b) {
        const double d0 =
            (frames[0].legs[a].platform_attachment - frames[0].legs[b].platform_attachment).norm();
        const double d =
            (frame.legs[a].platform_attachment - frame.legs[b].platform_attachment).norm();
        EXPECT_NEAR(d, d0, kRigid);
      }
    }
  }
  EXPECT_GT(moved, 0.01);  // a motion of the order of the steps, not round-off
}

TEST(JointPath, RigidMechanismHasOnePose) {
  const Mechanism m(SpecFromTexts({"R-R-R", "R-R-R", "R-R-R"}, "general", "general"));
  const JointPath path = SampleJointPath(m, DisplayRealisation(m), 12, 0.04, 7);
  EXPECT_FALSE(path.moved);
  EXPECT_EQ(path.poses.size(), 1u);
  EXPECT_FALSE(path.detail.empty());
}

TEST(JointPath, TsaiPlatformOnlyTranslates) {
  // Tsai's 3-UPU in its translational mode: every platform point moves by
  // the same vector (the walk keeps the declared relations).
  const Mechanism m(
      SpecFromTexts({"R_|_R-P-R_|_R; 1||5; 2||4", "R_|_R-P-R_|_R; 1||5; 2||4",
                     "R_|_R-P-R_|_R; 1||5; 2||4"},
                    "general", "general"));
  const auto frames = Walk(m, 10);
  ASSERT_GT(frames.size(), 5u);
  for (const MechanismGeometry& frame : frames) {
    const Eigen::Vector3d shift =
        frame.legs[0].platform_attachment - frames[0].legs[0].platform_attachment;
    for (int l = 1; l < 3; ++l) {
      EXPECT_LT((frame.legs[l].platform_attachment - frames[0].legs[l].platform_attachment -
                 shift).norm(),
                kRigid);
    }
  }
}

TEST(JointPath, SameSeedSamePath) {
  const Mechanism m(SpecFromTexts({"R||R||R", "R||R||R", "R||R||R"}, "parallel", "parallel"));
  const Realisation display = DisplayRealisation(m);
  const JointPath a = SampleJointPath(m, display, 6, 0.04, 3);
  const JointPath b = SampleJointPath(m, display, 6, 0.04, 3);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) EXPECT_EQ(a.poses[i], b.poses[i]);
}

}  // namespace
}  // namespace pocsynth::engine
