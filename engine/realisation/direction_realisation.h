// A generic realisation of the direction classes of a closure: one unit
// vector per class, honouring every perpendicularity, seeded.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/model/closure.h"

namespace pocsynth::engine {

/// Smallest |sin| or |cos| between two directions that the closure leaves
/// unrelated: below it a sample is too close to a special position and is
/// drawn again (random unit vectors fall below 1e-3 with probability ~1e-6).
inline constexpr double kGenericAngleTolerance = 1e-3;
/// Residual below which a realised perpendicularity counts as exact.
inline constexpr double kDirectionTolerance = 1e-12;

struct DirectionRealisation {
  /// Unit vector per direction node (indexed like Closure direction nodes;
  /// every node of a class holds the class vector).
  std::vector<Eigen::Vector3d> node;
  /// False when no sample within the attempts avoided every unstated
  /// relation (the closure may be missing a forced relation).
  bool generic = true;
  const Eigen::Vector3d& Of(int joint) const { return node[joint]; }
};

/// Realises the directions. Throws InvalidMechanism when no geometry
/// satisfies the perpendicularities (a class would need a direction normal to
/// three independent ones).
DirectionRealisation RealiseDirections(const Closure& closure, std::uint64_t seed);
/// The same without an exception where no directions exist (an expected
/// outcome of an enumeration): nullopt, with RealiseDirections' message in
/// `why` if given.
std::optional<DirectionRealisation> TryRealiseDirections(const Closure& closure,
                                                         std::uint64_t seed,
                                                         std::string* why = nullptr);

}  // namespace pocsynth::engine
