// Disjoint sets with path halving and union by size.
#pragma once

#include <vector>

namespace affmap {

/// Disjoint sets over 0..size()-1; near-constant time per operation.
class UnionFind {
 public:
  /// Adds a new singleton set and returns its element.
  int Add();
  /// The representative of x's set.
  int Find(int x);
  /// The representative of x's set, without shortening paths (for const users).
  int Root(int x) const;
  /// Joins the sets of a and b.
  void Union(int a, int b);
  /// Number of elements.
  int size() const { return static_cast<int>(parent_.size()); }
  /// Forgets every element.
  void Clear();

 private:
  std::vector<int> parent_;
  std::vector<int> set_size_;
};

}  // namespace affmap
