// The vote over realisations (realisation_vote.h).
#include "engine/analysis/realisation_vote.h"

#include <tuple>
#include <utility>
#include <vector>

#include "engine/analysis/engine_agreement.h"
#include "engine/error.h"

namespace pocsynth::engine {
namespace {

// A salt of its own, so that the vote's realisations are none of those the
// routes already derive from their seeds (resampling, walks).
constexpr std::uint64_t kVoteSalt = 0x70fe;

// Where a route's answer comes from: the first sample whose figures more
// than half of the samples share and, among the samples with those figures,
// whose mobility class is the most common (the class is voted second: a
// topology's figures can be clear at realisations whose reference
// configurations differ in kind). Without a majority of figures, the first
// sample. Returns the sample and how many samples share its figures.
template <class Item, class Figures, class Class>
std::pair<std::size_t, int> Majority(const std::vector<Item>& samples, Figures figures,
                                     Class mobility_class) {
  const int n = static_cast<int>(samples.size());
  const auto count = [&](auto&& same) {
    int c = 0;
    for (const Item& other : samples) c += same(other) ? 1 : 0;
    return c;
  };
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto key = figures(samples[i]);
    const int same = count([&](const Item& o) { return figures(o) == key; });
    if (2 * same <= n) continue;
    // The most common class among the majority's samples; the earliest
    // sample of it (ties go to the class met first).
    std::size_t kept = i;
    int best = 0;
    for (std::size_t j = i; j < samples.size(); ++j) {
      if (figures(samples[j]) != key) continue;
      const int with_class = count([&](const Item& o) {
        return figures(o) == key && mobility_class(o) == mobility_class(samples[j]);
      });
      if (with_class > best) {
        best = with_class;
        kept = j;
      }
    }
    return {kept, same};
  }
  const auto key = figures(samples[0]);
  return {0, count([&](const Item& o) { return figures(o) == key; })};
}

auto PocFigures(const VotedPoc& s) {
  return std::make_tuple(s.poc.dof, s.poc.t, s.poc.r, s.poc.mobility.decided, s.poc.status);
}
MobilityClass PocClass(const VotedPoc& s) { return s.poc.mobility.mobility_class; }

auto NumericFigures(const NumericResult& numeric) {
  return std::make_tuple(numeric.status, numeric.dof, numeric.t, numeric.r);
}
MobilityClass NumericClass(const NumericResult& numeric) {
  return numeric.finite.mobility_class;
}

}  // namespace

std::uint64_t VoteSeed(std::uint64_t first, int k) {
  std::uint64_t seed = first;
  for (int i = 0; i < k; ++i) seed = DeriveSeed(seed, kVoteSalt);
  return seed;
}

VotedPoc VotePocRoute(const Mechanism& mechanism, Realisation first, PocResult first_result,
                      bool name_directions, bool finite_mobility) {
  std::vector<VotedPoc> samples;
  samples.reserve(kVoteRealisations);
  const std::uint64_t first_seed = first.seed;
  samples.push_back({std::move(first), std::move(first_result), {}});
  for (int k = 1; k < kVoteRealisations; ++k) {
    // A realisation that fails (the relations admit no geometry at this
    // seed) casts no vote; the first one exists, so the vote has a sample.
    std::optional<Realisation> geometry = TryRealiseGeometry(mechanism, VoteSeed(first_seed, k));
    if (!geometry) continue;
    PocResult poc = AnalyzePoc(mechanism, *geometry, name_directions, finite_mobility);
    samples.push_back({std::move(*geometry), std::move(poc), {}});
  }
  const auto [kept, agreeing] = Majority(samples, PocFigures, PocClass);
  VotedPoc out = std::move(samples[kept]);
  out.vote = {static_cast<int>(samples.size()), agreeing};
  return out;
}

VotedNumeric VoteNumericRoute(const Mechanism& mechanism, NumericResult first,
                              const NumericOptions& options) {
  std::vector<NumericResult> samples;
  samples.reserve(kVoteRealisations);
  samples.push_back(std::move(first));
  for (int k = 1; k < kVoteRealisations; ++k) {
    NumericOptions at = options;
    at.seed = VoteSeed(options.seed, k);
    try {
      samples.push_back(CheckNumerically(mechanism, at));
    } catch (const InvalidMechanism&) {
      // No geometry at this seed: no vote (the first check found one).
    }
  }
  const auto [kept, agreeing] = Majority(samples, NumericFigures, NumericClass);
  return {std::move(samples[kept]), {static_cast<int>(samples.size()), agreeing}};
}

bool NeedsVote(const PocResult& poc, const NumericResult& numeric) {
  // Not comparable (an ambiguous rank, an undecided finite motion) is a
  // doubt too: another realisation may decide it.
  if (!EnginesAgree(poc, numeric)) return true;
  // Agreeing on a rigid declared topology: the class of a reference
  // configuration that does not move lists nothing (the first-order-mobile,
  // finitely rigid rows are most of the shaky ones: 980 of the 4-joint
  // catalogue's 1 063 doubtful rows), so no vote is spent on it.
  if (poc.dof == 0) return false;
  return poc.mobility.mobility_class != MobilityClass::kRegular ||
         numeric.finite.mobility_class != MobilityClass::kRegular;
}

}  // namespace pocsynth::engine
