// A read-only map from voxel keys to runs of a flat array, with open addressing: the lookups of
// the context features and the neighbour search are latency-bound, and std::unordered_map
// costs two dependent cache misses and a division per lookup.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace affmap::plugins {

/// The slot hash of a voxel key for the open-addressing tables over voxel keys (Fibonacci
/// hashing: the key's bits mixed into the high bits, taken from bit 20 up).
inline size_t VoxelKeyHash(int64_t key) {
  return static_cast<size_t>((static_cast<uint64_t>(key) * 0x9E3779B97F4A7C15ull) >> 20);
}

/// A power-of-two table size (at least 16) keeping an open-addressing table of `entries` keys at
/// most half full.
inline size_t OpenAddressingCapacity(size_t entries) {
  size_t capacity = 16;
  while (capacity < 2 * entries) capacity *= 2;
  return capacity;
}

/// Items grouped by voxel key. Build once from (key, item) pairs; Find a key's items.
template <typename Item>
class VoxelIndex {
 public:
  /// One key's items: items()[first .. first + count).
  struct Run {
    int64_t key = 0;
    uint32_t first = 0;
    uint32_t count = 0;
  };

  /// Groups the items by key, keeping their given order within a key.
  explicit VoxelIndex(std::vector<std::pair<int64_t, Item>> keyed) {
    std::stable_sort(keyed.begin(), keyed.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    const size_t capacity = OpenAddressingCapacity(keyed.size());
    mask_ = capacity - 1;
    slots_.assign(capacity, Slot{});
    items_.reserve(keyed.size());
    for (size_t i = 0; i < keyed.size(); ++i) {
      if (i == 0 || keyed[i].first != keyed[i - 1].first) Insert(keyed[i].first);
      items_.push_back(keyed[i].second);
      ++slots_[last_slot_].count;
      ++runs_.back().count;
    }
  }

  /// Every key's run, in increasing key order: a scan over them reads memory in order.
  std::span<const Run> runs() const { return runs_; }
  /// The items of a run.
  std::span<const Item> items(const Run& run) const {
    return {items_.data() + run.first, run.count};
  }

  /// The items of a key, empty when it has none.
  std::span<const Item> Find(int64_t key) const {
    for (size_t slot = VoxelKeyHash(key) & mask_;; slot = (slot + 1) & mask_) {
      const Slot& s = slots_[slot];
      if (s.count == 0) return {};
      if (s.key == key) return items(s);
    }
  }

 private:
  using Slot = Run;  ///< a hash slot: a run, or empty when its count is 0

  void Insert(int64_t key) {
    size_t slot = VoxelKeyHash(key) & mask_;
    while (slots_[slot].count != 0) slot = (slot + 1) & mask_;
    slots_[slot] = {key, static_cast<uint32_t>(items_.size()), 0};
    last_slot_ = slot;
    runs_.push_back({key, static_cast<uint32_t>(items_.size()), 0});
  }

  std::vector<Slot> slots_;
  std::vector<Run> runs_;
  std::vector<Item> items_;
  size_t mask_ = 0;
  size_t last_slot_ = 0;
};

}  // namespace affmap::plugins
