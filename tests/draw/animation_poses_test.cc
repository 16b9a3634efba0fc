// Animation poses along the finite motion: a rigid platform that moves for
// mobile mechanisms, one frame for rigid ones, the declared mode kept.
#include "draw/animation_poses.h"

#include <gtest/gtest.h>

#include "engine/notation/mechanism_json.h"

namespace pocsynth::draw {
using namespace engine;
namespace {

// Platform distances along the path: the loop-closure tolerance of the
// projection carried through a few joint compositions at unit scale.
constexpr double kRigid = 1e-8;

AnimationPoses Animate(const Mechanism& m, int poses = 12) {
  const Realisation display = DisplayRealisation(m);
  return SampleAnimation(m, display, poses, 0.04, 7);
}

TEST(AnimationPoses, PlatformMovesAsOneRigidBody) {
  const Mechanism m(SpecFromTexts({"R_|_P-S", "R_|_P-S", "R_|_P-S"}, "coplanar", "general"));
  const AnimationPoses a = Animate(m);
  ASSERT_EQ(a.path_poses, 13) << a.detail;
  ASSERT_EQ(a.frames.size(), 13u + 11u);  // out and back, ends once
  double moved = 0.0;
  const auto& first = a.frames.front().legs;
  for (const MechanismGeometry& frame : a.frames) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT((frame.legs[i].base_attachment - first[i].base_attachment).norm(), kRigid);
      moved = std::max(moved, (frame.legs[i].platform_attachment - first[i].platform_attachment).norm());
      for (int j = i + 1; j < 3; ++j) {
        EXPECT_NEAR((frame.legs[i].platform_attachment - frame.legs[j].platform_attachment).norm(),
                    (first[i].platform_attachment - first[j].platform_attachment).norm(), kRigid);
      }
    }
  }
  EXPECT_GT(moved, 0.01);  // a motion of the order of the steps, not round-off
  // Back where it started after the loop's last frame.
  EXPECT_LT((a.frames[1].legs[0].platform_attachment - a.frames.back().legs[0].platform_attachment)
                .norm(),
            kRigid);
}

TEST(AnimationPoses, RigidMechanismHasOneFrame) {
  const Mechanism m(SpecFromTexts({"R-R-R", "R-R-R", "R-R-R"}, "general", "general"));
  const AnimationPoses a = Animate(m);
  EXPECT_TRUE(a.rigid);
  EXPECT_EQ(a.frames.size(), 1u);
  EXPECT_FALSE(a.detail.empty());
}

TEST(AnimationPoses, TsaiPlatformOnlyTranslates) {
  // Tsai's 3-UPU in its translational mode: every platform point moves by
  // the same vector (poses that break the declared relations are cut).
  const std::string leg = "R_|_R-P-R_|_R; 1||5; 2||4";
  const Mechanism m(SpecFromTexts({leg, leg, leg}, "general", "general"));
  const AnimationPoses a = Animate(m, 10);
  ASSERT_GT(a.path_poses, 1) << a.detail;
  const auto& first = a.frames.front().legs;
  for (const MechanismGeometry& frame : a.frames) {
    const Eigen::Vector3d shift = frame.legs[0].platform_attachment - first[0].platform_attachment;
    for (int l = 1; l < 3; ++l) {
      EXPECT_LT((frame.legs[l].platform_attachment - first[l].platform_attachment - shift).norm(),
                kRigid);
    }
  }
}

}  // namespace
}  // namespace pocsynth::draw
