// Greedy most-constrained-first construction: a class normal to one known
// direction is drawn on the circle, to two it is their cross product.
#include "engine/realisation/direction_realisation.h"


#include <Eigen/Geometry>
#include <fmt/format.h>

#include "engine/error.h"
#include "engine/random.h"

namespace pocsynth::engine {

namespace {

constexpr int kAttempts = 64;

Eigen::Vector3d RandomUnit(Random& rng) {
  Eigen::Vector3d v;
  do {
    v = {rng.Normal(), rng.Normal(), rng.Normal()};
  } while (v.norm() < 1e-6);
  return v.normalized();
}

// The closure's direction classes and their perpendicularity graph, read
// once per realisation (not once per attempt).
struct ClassGraph {
  std::vector<int> classes;
  std::vector<std::pair<int, int>> perpendicular;
  std::vector<std::vector<int>> neighbours;
};

ClassGraph GraphOf(const Closure& closure) {
  ClassGraph graph;
  const int nodes = closure.DirectionNodeCount();
  for (int node = 0; node < nodes; ++node) {
    if (closure.DirectionOfNode(node) == node) graph.classes.push_back(node);
  }
  graph.perpendicular = closure.PerpendicularPairs();
  graph.neighbours.resize(nodes);
  for (const auto& [a, b] : graph.perpendicular) {
    graph.neighbours[a].push_back(b);
    graph.neighbours[b].push_back(a);
  }
  return graph;
}

// Rank cut for the known normals of a class: they are unit vectors, either
// independent (well above kGenericAngleTolerance apart) or parallel up to
// round-off.
constexpr double kNormalRankCut = 1e-9;

// One attempt; returns false if some class had no room left.
bool TryRealise(const Closure& closure, const ClassGraph& graph, Random& rng,
                std::vector<Eigen::Vector3d>& vectors, std::vector<char>& done) {
  const int nodes = closure.DirectionNodeCount();
  done.assign(nodes, 0);
  for (std::size_t step = 0; step < graph.classes.size(); ++step) {
    int best = -1, best_known = -1, best_degree = -1;
    for (int c : graph.classes) {
      if (done[c]) continue;
      int known = 0;
      for (int n : graph.neighbours[c]) known += done[n];
      const int degree = static_cast<int>(graph.neighbours[c].size());
      if (known > best_known || (known == best_known && degree > best_degree)) {
        best = c, best_known = known, best_degree = degree;
      }
    }
    // Orthonormal basis of the known normals (Gram-Schmidt: at most three
    // unit vectors in R^3, so no decomposition is needed).
    Eigen::Vector3d basis[3];
    int rank = 0;
    for (int n : graph.neighbours[best]) {
      if (!done[n]) continue;
      Eigen::Vector3d w = vectors[n];
      for (int i = 0; i < rank; ++i) w -= basis[i].dot(w) * basis[i];
      const double norm = w.norm();
      if (norm <= kNormalRankCut) continue;
      if (rank == 3) return false;
      basis[rank++] = w / norm;
    }
    if (rank >= 3) return false;
    Eigen::Vector3d v = RandomUnit(rng);
    if (best_known > 0) {
      // Project onto the null space of the known normals.
      for (int i = 0; i < rank; ++i) v -= basis[i].dot(v) * basis[i];
      if (v.norm() < 1e-6) return false;
      v.normalize();
    }
    vectors[best] = v;
    done[best] = 1;
  }
  for (int node = 0; node < nodes; ++node) vectors[node] = vectors[closure.DirectionOfNode(node)];
  for (const auto& [a, b] : graph.perpendicular) {
    if (std::abs(vectors[a].dot(vectors[b])) > 1e-9) return false;
  }
  return true;
}

// True when the sample shows no relation between joint directions that the
// closure does not state (parallel or perpendicular).
bool IsGeneric(const Closure& closure, const std::vector<Eigen::Vector3d>& vectors) {
  for (int a = 0; a < closure.size(); ++a) {
    for (int b = a + 1; b < closure.size(); ++b) {
      if (closure.Parallel(a, b)) continue;
      const double cross = vectors[a].cross(vectors[b]).norm();
      if (cross < kGenericAngleTolerance) return false;
      if (!closure.Perpendicular(a, b) &&
          std::abs(vectors[a].dot(vectors[b])) < kGenericAngleTolerance) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

std::optional<DirectionRealisation> TryRealiseDirections(const Closure& closure,
                                                         std::uint64_t seed, std::string* why) {
  Random rng(seed);
  DirectionRealisation result;
  result.node.assign(closure.DirectionNodeCount(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> last_valid;
  const ClassGraph graph = GraphOf(closure);
  std::vector<char> done;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    if (!TryRealise(closure, graph, rng, result.node, done)) continue;
    if (IsGeneric(closure, result.node)) return result;
    last_valid = result.node;
  }
  if (!last_valid.empty()) {
    result.node = last_valid;
    result.generic = false;
    return result;
  }
  // Either no geometry exists, or every one needs a parallelism that is not
  // stated (the relations leave a choice the construction did not take):
  // the message says both, as this code cannot tell them apart.
  if (why != nullptr) {
    *why =
        "mechanism: no directions satisfy the perpendicularities in general position (a "
        "direction would have to be perpendicular to three independent ones); if a geometry "
        "exists it needs two axes parallel that no relation states - state it";
  }
  return std::nullopt;
}

DirectionRealisation RealiseDirections(const Closure& closure, std::uint64_t seed) {
  std::string why;
  std::optional<DirectionRealisation> directions = TryRealiseDirections(closure, seed, &why);
  if (!directions) throw InvalidMechanism(why);
  return std::move(*directions);
}

}  // namespace pocsynth::engine
