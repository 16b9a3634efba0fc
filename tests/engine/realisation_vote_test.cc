// The vote over realisations (engine/analysis/realisation_vote.h): rows whose
// single-realisation result depends on the seed get one answer at every
// seed. The rows are from the v6 3-leg, 5-joint catalogue
// (`pocsynth enumerate --legs 3 --max-joints 5`): rows whose routes
// disagreed at the default seeds, plus the example the issue names
// (`3-P_|_R#P#R; 2||4, base parallel, platform coplanar`, 10 of 12 seeds
// 1 DOF); each was checked by hand to change its single-realisation figures
// with the seed, which the second test asserts, so the first can fail.
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/analysis/engine_agreement.h"
#include "engine/analysis/mechanism_analysis.h"
#include "engine/analysis/realisation_vote.h"
#include "engine/notation/mechanism_notation.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {
namespace {

const std::vector<std::string> kSeedDependentRows = {
    "3-R-R||P||R_|_P; 1_|_5, base parallel, platform parallel",
    "3-R-R_|_P-P_|_P; 1_|_4; 1_|_5; 2_|_5, platform coplanar",
    "3-R-R-P-P-P; 1_|_3; 1_|_5; 2_|_4; 2_|_5; 3_|_5, base concurrent, platform coplanar",
    "3-P_|_R#P#R; 2||4, base parallel, platform coplanar",
    "3-P_|_R||R-R||R; 1_|_4, base coplanar, platform orthogonal",
    "3-R-R||R#P#P; 1_|_5; 2_|_5, platform coplanar",
    "3-R||P#R||P-R; 1#3; 1_|_5, base coplanar, platform coplanar",
    "3-R-R-P-P-P; 1_|_5; 2_|_4; 2_|_5; 3_|_5, base orthogonal, platform coplanar",
};

constexpr int kSeeds = 12;

// The first realisations of the s-th run: the defaults for s = 0.
AnalysisOptions SeedOptions(int s, bool vote) {
  AnalysisOptions options;
  options.vote = vote;
  options.degeneracy = RunWhen::kNever;
  if (s > 0) {
    options.poc_seed = DeriveSeed(kDefaultPocSeed, 1000 + s);
    options.numeric_seed = DeriveSeed(kDefaultNumericSeed, 1000 + s);
  }
  return options;
}

// What a row answers: the finite figures and the engines' verdict.
std::tuple<int, int, int, Verdict> Answer(const Mechanism& m, const AnalysisOptions& options) {
  const MechanismAnalysis a = AnalyseMechanism(m, options);
  const Verdict verdict = a.summary.numeric
                              ? VerdictOf(a.summary.numeric->compared, a.summary.numeric->agrees)
                              : Verdict::kNotCompared;
  return {a.summary.dof, a.summary.t, a.summary.r, verdict};
}

std::string Text(const std::tuple<int, int, int, Verdict>& answer) {
  return fmt::format("DOF {} {}, {}", std::get<0>(answer),
                     MotionLabel(std::get<1>(answer), std::get<2>(answer)),
                     VerdictText(std::get<3>(answer)));
}

TEST(RealisationVote, SeedDependentRowsGetOneAnswerAtTwelveSeeds) {
  for (const std::string& text : kSeedDependentRows) {
    const Mechanism m(ParseMechanismNotation(text));
    const auto first = Answer(m, SeedOptions(0, true));
    EXPECT_EQ(std::get<3>(first), Verdict::kAgree) << text << ": " << Text(first);
    for (int s = 1; s < kSeeds; ++s) {
      const auto answer = Answer(m, SeedOptions(s, true));
      EXPECT_EQ(answer, first) << text << " at seed run " << s << ": " << Text(answer)
                               << ", at the default seeds " << Text(first);
    }
  }
}

TEST(RealisationVote, TheRowsDependOnTheSeedWithoutIt) {
  for (const std::string& text : kSeedDependentRows) {
    const Mechanism m(ParseMechanismNotation(text));
    std::set<std::tuple<int, int, int, Verdict>> answers;
    for (int s = 0; s < kSeeds; ++s) answers.insert(Answer(m, SeedOptions(s, false)));
    EXPECT_GT(answers.size(), 1u) << text << ": one answer at every seed without the vote";
  }
}

TEST(RealisationVote, AgreeingRegularResultsNeedNoVote) {
  // Tsai's 3-UPU (examples/tsai-3-upu-translational.json): 3T, regular,
  // both routes agree at the first realisations.
  const Mechanism m(
      ParseMechanismNotation("3-R_|_R-P-R_|_R; 1||5; 2||4, base coplanar, platform coplanar"));
  const MechanismAnalysis a = AnalyseMechanism(m, AnalysisOptions{});
  EXPECT_FALSE(a.poc_vote.ran());
  EXPECT_FALSE(a.numeric_vote.ran());
  EXPECT_EQ(a.summary.t, 3);
}

TEST(RealisationVote, TheKeptAnswerIsTheMajorityOfTheSamples) {
  const Mechanism m(ParseMechanismNotation(kSeedDependentRows[0]));
  const MechanismAnalysis a = AnalyseMechanism(m, AnalysisOptions{});
  ASSERT_TRUE(a.poc_vote.ran());
  EXPECT_EQ(a.poc_vote.samples, kVoteRealisations);
  EXPECT_TRUE(a.poc_vote.majority());
  // Count independently: the POC route on each of the vote's realisations.
  int same = 0;
  for (int k = 0; k < kVoteRealisations; ++k) {
    const PocResult poc = AnalyzePoc(m, RealiseGeometry(m, VoteSeed(kDefaultPocSeed, k)), false);
    same += poc.dof == a.poc.dof && poc.t == a.poc.t && poc.r == a.poc.r ? 1 : 0;
  }
  EXPECT_EQ(same, a.poc_vote.agreeing);
  // The kept realisation is one of the vote's.
  bool among = false;
  for (int k = 0; k < kVoteRealisations; ++k) among |= VoteSeed(kDefaultPocSeed, k) == a.geometry.seed;
  EXPECT_TRUE(among) << a.geometry.seed;
}

}  // namespace
}  // namespace pocsynth::engine
