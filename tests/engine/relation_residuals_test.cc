// The declared relations as equations: they vanish on the realisation, their
// Jacobian is the derivative of the residuals (against central differences),
// and they tell relations the motion keeps from ones it breaks.
#include "engine/numeric/relation_residuals.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/model/mechanism.h"
#include "engine/notation/mechanism_json.h"
#include "engine/numeric/loop_kinematics.h"
#include "engine/random.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {
namespace {

std::vector<std::string> Copies(const std::string& chain, int count) {
  return std::vector<std::string>(count, chain);
}

Eigen::VectorXd ResidualAt(const LoopKinematics& kinematics, const RelationResiduals& relations,
                           const JointVector& q) {
  LoopState state;
  kinematics.Evaluate(q, state);
  return relations.Residual(kinematics.MovedAxes(state));
}

JointVector RandomJoints(int n, std::uint64_t seed, double scale) {
  Random random(seed);
  JointVector q(n);
  for (int i = 0; i < n; ++i) q(i) = scale * random.Normal();
  return q;
}

struct Named {
  const char* what;
  std::vector<std::string> legs;
  const char* base;
  const char* platform;
};

// Every kind of equation: parallel and perpendicular classes across a
// perpendicular joint (Tsai's UPU leg), coaxial, common point (S), coplanar
// lines and prismatic directions in a plane, classes merged across legs.
const Named kMechanisms[] = {
    {"Tsai 3-UPU", Copies("R_|_R-P-R_|_R; 1||5; 2||4", 3), "coplanar", "coplanar"},
    {"3-R#P_|_P-P-R", Copies("R#P_|_P-P-R; 1#3; 2_|_4; 3||5", 3), "coplanar", "general"},
    {"3-R*R_|_P||R#R", Copies("R*R_|_P||R#R; 1*4; 1_|_5", 3), "concurrent", "coplanar"},
    {"3-R/R-R-R", Copies("R-R-R-R; 1/3", 2), "general", "general"},
    {"3-RPS", Copies("R_|_P-S", 3), "coplanar", "general"},
    {"3-R#R#R#R", Copies("R#R#R-R; 1#3", 3), "parallel", "concurrent"},
};

TEST(RelationResiduals, VanishOnTheRealisation) {
  for (const Named& named : kMechanisms) {
    const Mechanism m(SpecFromTexts(named.legs, named.base, named.platform));
    const Realisation geometry = RealiseGeometry(m, 7);
    const LoopKinematics kinematics(m, geometry);
    const RelationResiduals relations(m);
    EXPECT_LT(ResidualAt(kinematics, relations, JointVector::Zero(m.total_joints())).norm(),
              1e-9)
        << named.what;
  }
}

TEST(RelationResiduals, JacobianIsTheDerivativeOfTheResiduals) {
  // Away from the realisation (and off the loop closure: the Jacobian holds
  // for any joint vector), against central differences; their error is
  // O(h^2) ~ 1e-10 at unit scale.
  constexpr double kStep = 1e-5;
  for (const Named& named : kMechanisms) {
    const Mechanism m(SpecFromTexts(named.legs, named.base, named.platform));
    const Realisation geometry = RealiseGeometry(m, 3);
    const LoopKinematics kinematics(m, geometry);
    const RelationResiduals relations(m);
    ASSERT_GT(relations.rows(), 0) << named.what;
    const JointVector q = RandomJoints(m.total_joints(), 17, 0.3);
    LoopState state;
    kinematics.Evaluate(q, state);
    const Eigen::MatrixXd jacobian = relations.Jacobian(kinematics.MovedAxes(state), state);
    ASSERT_EQ(jacobian.rows(), relations.rows());
    ASSERT_EQ(jacobian.cols(), m.total_joints());
    for (int i = 0; i < m.total_joints(); ++i) {
      JointVector plus = q;
      JointVector minus = q;
      plus(i) += kStep;
      minus(i) -= kStep;
      const Eigen::VectorXd difference =
          (ResidualAt(kinematics, relations, plus) - ResidualAt(kinematics, relations, minus)) /
          (2 * kStep);
      EXPECT_LT((jacobian.col(i) - difference).cwiseAbs().maxCoeff(), 1e-7)
          << named.what << ", joint " << i;
    }
  }
}

TEST(RelationResiduals, KeptRelationsStayZeroBrokenOnesDoNot) {
  // A single leg moves freely (no loop): R||R||R keeps 1||3 under every
  // motion; R_|_R_|_R; 1||3 loses it when joint 2 turns; R#R#R with a
  // coplanar class of three lines loses it when joint 2 turns (line 3 turns
  // about line 2 out of the plane of 1 and 2).
  struct Leg {
    const char* chain;
    bool kept;
  };
  for (const Leg& leg : {Leg{"R||R||R", true}, Leg{"R*R*R", true}, Leg{"P-R||R||R; 1_|_3", true},
                         Leg{"R_|_R_|_R; 1||3", false}, Leg{"R#R#R; 1#3", false},
                         Leg{"R_|_P-R; 1||3", true}}) {
    const Mechanism m(SpecFromTexts({leg.chain}, "general", "general"));
    const Realisation geometry = RealiseGeometry(m, 5);
    const LoopKinematics kinematics(m, geometry);
    const RelationResiduals relations(m);
    const JointVector q = RandomJoints(m.total_joints(), 23, 0.4);
    const double residual =
        relations.empty() ? 0.0 : ResidualAt(kinematics, relations, q).norm();
    if (leg.kept) {
      EXPECT_LT(residual, 1e-12) << leg.chain;
    } else {
      EXPECT_GT(residual, 1e-3) << leg.chain;
    }
  }
}

TEST(RelationResiduals, NeighboursAloneNeedNoEquation) {
  const Mechanism m(SpecFromTexts(Copies("R_|_P-S", 3), "general", "general"));
  // The S's three lines meet pairwise: 1 and 3 of the S are not neighbours
  // (one equation per leg); every other stated pair is a neighbour pair.
  EXPECT_EQ(RelationResiduals(m).rows(), 3);
  const Mechanism none(SpecFromTexts(Copies("U-P-U", 3), "general", "general"));
  EXPECT_TRUE(RelationResiduals(none).empty());
}

TEST(RelationResiduals, ProjectionKeepsTheRelations) {
  // From a random nearby joint vector the projection lands on the loop
  // closure with every declared relation holding (FindViolatedRelation is
  // the independent check); the plain closure projection loses one.
  const Mechanism m(
      SpecFromTexts(Copies("R#P_|_P-P-R; 1#3; 2_|_4; 3||5", 3), "coplanar", "general"));
  const Realisation geometry = RealiseGeometry(m, 9);
  const LoopKinematics kinematics(m, geometry);
  const RelationResiduals relations(m);
  JointVector keeping = RandomJoints(m.total_joints(), 31, 0.05);
  JointVector loose = keeping;
  LoopState state;
  ASSERT_TRUE(ProjectKeeping(kinematics, keeping, state, relations));
  EXPECT_EQ(FindViolatedRelation(m.closure(), kinematics.MovedAxes(state), 1e-9), "");
  EXPECT_GT(keeping.norm(), 1e-3);  // it moved
  ASSERT_TRUE(kinematics.Project(loose, state));
  EXPECT_NE(FindViolatedRelation(m.closure(), kinematics.MovedAxes(state), 1e-7), "");
}

}  // namespace
}  // namespace pocsynth::engine
