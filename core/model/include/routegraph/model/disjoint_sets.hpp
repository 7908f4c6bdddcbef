#pragma once
// Union-find over element indices 0..n-1 (path halving, union by linking roots): connected
// components of graphs in any representation, in near-linear time and without recursion.
#include <cstddef>
#include <numeric>
#include <vector>

namespace routegraph::model {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t count = 0) : parent_(count) { std::iota(parent_.begin(), parent_.end(), std::size_t{0}); }
  /// The representative of i's set. i < size().
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  /// Joins the sets of a and b; true if they were different. b's representative stays the
  /// representative of the joined set.
  bool unite(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    parent_[a] = b;
    return true;
  }
  /// Joins like unite, but the lower of the two representatives represents the joined set (the
  /// representative of a component is then its lowest element: deterministic orders).
  bool unite_lowest(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    if (a < b) parent_[b] = a;
    else parent_[a] = b;
    return true;
  }
  /// Adds singleton sets up to `count` elements (no-op if there are already as many).
  void grow(std::size_t count) {
    for (std::size_t i = parent_.size(); i < count; ++i) parent_.push_back(i);
  }
  std::size_t size() const noexcept { return parent_.size(); }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace routegraph::model
