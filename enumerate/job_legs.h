// The legs of a job: every generated leg and a designer's own (--with-leg),
// each parsed or generated once and checked once, with the table the
// pipeline shares read-only.
#pragma once

#include <string>
#include <vector>

#include "enumerate/item_analysis.h"
#include "enumerate/leg_generator.h"

namespace pocsynth::enumerate {

struct JobLegs {
  std::vector<GeneratedLeg> generated;
  LegTable table;
};

/// A designer's leg as the generator would emit it: `chain` parsed, closed
/// and checked once (CheckLeg gives its own POC and leg_invariant); its
/// clause positions name `label`. Throws InvalidMechanism, naming `label`,
/// for a chain that does not parse or close, or is not a valid leg.
GeneratedLeg LegOfChain(const std::string& chain, const std::string& label);

/// Generates the legs of up to `max_joints` joints, then adds `extra_chains`
/// (e.g. 6-joint U-P-S beside generated legs of up to 5 joints) where their
/// closed matrix is new, and builds the table, on at most `threads` threads
/// (0: every core), as the job's --threads says. Throws InvalidMechanism for
/// an extra leg LegOfChain refuses.
JobLegs BuildJobLegs(int max_joints, const std::vector<std::string>& extra_chains = {},
                     int threads = 0);

}  // namespace pocsynth::enumerate
