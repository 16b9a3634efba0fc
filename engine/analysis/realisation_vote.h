// A route's finite result decided over realisations, not on one: where the
// two routes do not agree at their first realisations, or agree on a motion
// whose reference configuration is not regular, each route is run on further
// generic realisations and the result that a majority of them finds is the
// route's answer.
//
// Why: a topology's mobility is a generic property, the same on an open dense
// set of geometries, so every random realisation should find it. Measured on
// the 3-leg, 5-joint catalogue, 759 rows disagreed at the default seeds;
// built with the vote, 11 do (none listed), and the outlying realisations
// were shaky reference configurations (a lower t, or a DOF from a branch
// point) in all but a handful.
#pragma once

#include <cstdint>
#include <optional>

#include "engine/model/mechanism.h"
#include "engine/numeric/screw_check.h"
#include "engine/poc/mobility.h"
#include "engine/realisation/geometric_realisation.h"

namespace pocsynth::engine {

/// Realisations a vote samples (the first one included): odd, so that two
/// answers cannot tie at a majority.
inline constexpr int kVoteRealisations = 7;

/// How a route's answer was decided: `samples` realisations, of which
/// `agreeing` found the answer kept; samples == 1 where no vote ran.
struct RealisationVote {
  int samples = 1;
  int agreeing = 1;
  bool ran() const { return samples > 1; }
  /// More than half of the samples found the kept answer.
  bool majority() const { return 2 * agreeing > samples; }
  bool operator==(const RealisationVote&) const = default;
};

/// The seed of the k-th realisation of a vote that starts at `first`
/// (k = 0 is `first`).
std::uint64_t VoteSeed(std::uint64_t first, int k);

/// The POC route voted: its result on `first` (realised at `first.seed`) and
/// on kVoteRealisations - 1 further realisations of `mechanism`. The kept
/// result is one whose finite figures (DOF, t, r, decided, status) a
/// majority shares, of the class most common among those, with its
/// realisation; without a majority, the first.
struct VotedPoc {
  Realisation geometry;
  PocResult poc;
  RealisationVote vote;
};
VotedPoc VotePocRoute(const Mechanism& mechanism, Realisation first, PocResult first_result,
                      bool name_directions, bool finite_mobility);

/// The numeric check voted the same way, over CheckNumerically at seeds
/// VoteSeed(options.seed, k); the figures voted on are the status, DOF, t
/// and r, then the class.
struct VotedNumeric {
  NumericResult result;
  RealisationVote vote;
};
VotedNumeric VoteNumericRoute(const Mechanism& mechanism, NumericResult first,
                              const NumericOptions& options);

/// Whether a vote is needed: the routes do not agree at their first
/// realisations (they disagree, or one of them is undecided there), or they
/// agree on a mobile result whose reference configuration is not regular on
/// either route.
bool NeedsVote(const PocResult& poc, const NumericResult& numeric);

}  // namespace pocsynth::engine
