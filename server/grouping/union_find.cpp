#include "grouping/union_find.h"

#include <utility>

namespace affmap {

int UnionFind::Add() {
  parent_.push_back(size());
  set_size_.push_back(1);
  return size() - 1;
}

int UnionFind::Find(int x) {
  while (parent_[x] != x) {
    parent_[x] = parent_[parent_[x]];
    x = parent_[x];
  }
  return x;
}

int UnionFind::Root(int x) const {
  while (parent_[x] != x) x = parent_[x];
  return x;
}

void UnionFind::Union(int a, int b) {
  a = Find(a);
  b = Find(b);
  if (a == b) return;
  if (set_size_[a] < set_size_[b]) std::swap(a, b);
  parent_[b] = a;
  set_size_[a] += set_size_[b];
}

void UnionFind::Clear() {
  parent_.clear();
  set_size_.clear();
}

}  // namespace affmap
