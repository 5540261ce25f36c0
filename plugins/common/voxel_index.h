// A read-only map from voxel keys to runs of a flat array, with open addressing: the lookups of
// the context features and the neighbour search are latency-bound, and std::unordered_map
// costs two dependent cache misses and a division per lookup.
#pragma once

#include <algorithm>
#include <array>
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

/// Sorts (VoxelKey, item) pairs by key, keeping the given order among equal keys. A room spans a
/// few hundred cells per axis, so a counting sort per 21-bit coordinate field (least significant
/// first, skipping fields that do not vary) beats a comparison sort; fields spanning more than
/// 2^16 values fall back to std::stable_sort.
template <typename Item>
void StableSortByVoxelKey(std::vector<std::pair<int64_t, Item>>& keyed) {
  constexpr int64_t kFieldMask = (int64_t{1} << 21) - 1;
  constexpr int64_t kMaxFieldRange = int64_t{1} << 16;
  if (keyed.empty()) return;
  std::array<int64_t, 3> low{kFieldMask, kFieldMask, kFieldMask}, high{0, 0, 0};
  for (const auto& [key, item] : keyed) {
    for (int f = 0; f < 3; ++f) {
      const int64_t field = (key >> (21 * f)) & kFieldMask;
      low[f] = std::min(low[f], field);
      high[f] = std::max(high[f], field);
    }
  }
  for (int f = 0; f < 3; ++f) {
    if (high[f] - low[f] >= kMaxFieldRange) {
      std::stable_sort(keyed.begin(), keyed.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      return;
    }
  }
  std::vector<std::pair<int64_t, Item>> sorted(keyed.size());
  std::vector<uint32_t> start;
  for (int f = 0; f < 3; ++f) {
    if (high[f] == low[f]) continue;
    const auto field_of = [&](int64_t key) {
      return static_cast<size_t>(((key >> (21 * f)) & kFieldMask) - low[f]);
    };
    start.assign(static_cast<size_t>(high[f] - low[f]) + 2, 0);
    for (const auto& entry : keyed) ++start[field_of(entry.first) + 1];
    for (size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    for (auto& entry : keyed) sorted[start[field_of(entry.first)]++] = std::move(entry);
    keyed.swap(sorted);
  }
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
    StableSortByVoxelKey(keyed);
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
