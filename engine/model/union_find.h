// A small union-find over dense integer ids, used by the relation closure.
#pragma once

#include <numeric>
#include <vector>

namespace pocsynth::engine {

class UnionFind {
 public:
  explicit UnionFind(int size = 0) : parent_(size) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int Find(int x) const {
    while (parent_[x] != x) x = parent_[x];
    return x;
  }
  /// Joins the classes of a and b; the smaller root survives so that class
  /// ids do not depend on the order of unions. Returns true if they differed.
  bool Union(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a == b) return false;
    if (a < b) parent_[b] = a; else parent_[a] = b;
    return true;
  }
  bool Same(int a, int b) const { return Find(a) == Find(b); }
  /// Raw forest access, for copying a forest under an order-preserving
  /// renumbering (Closure::DisjointUnion): roots stay the smallest members.
  int Parent(int x) const { return parent_[x]; }
  void SetParent(int x, int parent) { parent_[x] = parent; }
  int size() const { return static_cast<int>(parent_.size()); }

 private:
  std::vector<int> parent_;
};

}  // namespace pocsynth::engine
