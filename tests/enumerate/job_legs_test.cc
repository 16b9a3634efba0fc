// The legs of a job are checked once: the own POC the check reports is the
// one AnalyzePoc finds for the leg alone (the independent computation the
// leg table used to repeat per leg), and a designer's leg is refused with
// its label.
#include <string>

#include <gtest/gtest.h>

#include "engine/error.h"
#include "engine/mechanism.h"
#include "engine/mobility.h"
#include "enumerate/job_legs.h"

namespace pocsynth::enumerate {
namespace {

TEST(JobLegs, CheckedPocIsTheLegsOwnAnalyzePoc) {
  const JobLegs job = BuildJobLegs(4, {"U-P-S"});
  ASSERT_EQ(job.generated.size(), job.table.summaries.size());
  ASSERT_EQ(job.generated.back().spec.label, "--with-leg 1");  // U-P-S, added last
  int spatial = 0;
  for (std::size_t i = 0; i < job.generated.size(); ++i) {
    const GeneratedLeg& leg = job.generated[i];
    engine::MechanismSpec single;
    single.legs.push_back(leg.spec);
    const engine::PocResult poc = engine::AnalyzePoc(engine::Mechanism(single));
    ASSERT_EQ(leg.t, poc.t) << leg.chain;
    ASSERT_EQ(leg.r, poc.r) << leg.chain;
    const LegSummary& summary = job.table.summaries[i];
    EXPECT_EQ(summary.t, poc.t) << leg.chain;
    EXPECT_EQ(summary.r, poc.r) << leg.chain;
    EXPECT_EQ(summary.joints, leg.joint_count) << leg.chain;
    EXPECT_EQ(summary.first_revolute, leg.spec.joints.front() == engine::JointType::kRevolute);
    EXPECT_EQ(summary.last_revolute, leg.spec.joints.back() == engine::JointType::kRevolute);
    spatial += poc.t == 3 && poc.r == 3;
  }
  EXPECT_GT(spatial, 0);  // some legs (U-P-S) are unconstrained
  // A generated leg given again adds nothing.
  EXPECT_EQ(BuildJobLegs(3, {"R||R||R"}).generated.size(), BuildJobLegs(3).generated.size());
}

TEST(JobLegs, ADesignersInvalidLegIsRefusedWithItsLabel) {
  for (const std::string chain : {"R||R||R||R", "R-R-R; 1/3", "X-R"}) {
    try {
      LegOfChain(chain, "--with-leg 2");
      ADD_FAILURE() << chain << " accepted";
    } catch (const InvalidMechanism& e) {
      EXPECT_NE(std::string(e.what()).find("--with-leg 2"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace pocsynth::enumerate
