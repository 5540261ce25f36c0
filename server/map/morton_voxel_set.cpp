#include "map/morton_voxel_set.h"

#include <algorithm>
#include <bit>

namespace affmap::map_internal {
namespace {

/// Spreads the low 21 bits of x to every third bit.
uint64_t Spread3(uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

/// Inverse of Spread3.
uint64_t Compact3(uint64_t x) {
  x &= 0x1249249249249249ULL;
  x = (x ^ (x >> 2)) & 0x10c30c30c30c30c3ULL;
  x = (x ^ (x >> 4)) & 0x100f00f00f00f00fULL;
  x = (x ^ (x >> 8)) & 0x1f0000ff0000ffULL;
  x = (x ^ (x >> 16)) & 0x1f00000000ffffULL;
  x = (x ^ (x >> 32)) & 0x1fffffULL;
  return x;
}

/// Spread3 of 0..15, for the 12-bit index of a voxel inside its block.
constexpr std::array<uint16_t, 16> MakeSpread4Table() {
  std::array<uint16_t, 16> table{};
  for (uint32_t v = 0; v < 16; ++v) {
    uint32_t spread = 0;
    for (int bit = 0; bit < 4; ++bit) spread |= ((v >> bit) & 1u) << (3 * bit);
    table[v] = static_cast<uint16_t>(spread);
  }
  return table;
}
constexpr std::array<uint16_t, 16> kSpread4 = MakeSpread4Table();

}  // namespace

uint64_t MortonCode(const octomap::OcTreeKey& key) {
  return Spread3(key[0]) | Spread3(key[1]) << 1 | Spread3(key[2]) << 2;
}

octomap::OcTreeKey KeyOfMortonCode(uint64_t code) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(Compact3(code)),
                            static_cast<octomap::key_type>(Compact3(code >> 1)),
                            static_cast<octomap::key_type>(Compact3(code >> 2)));
}

uint32_t MortonVoxelSet::LocalIndex(const octomap::OcTreeKey& key) {
  static_assert(kBlockBits == 4, "the table spreads 4 bits");
  return kSpread4[key[0] & kBlockMask] | kSpread4[key[1] & kBlockMask] << 1 |
         kSpread4[key[2] & kBlockMask] << 2;
}

MortonVoxelSet::Bits& MortonVoxelSet::FindOrAdd(uint64_t block_id) {
  auto [it, added] = index_.try_emplace(block_id, blocks_.size());
  if (added) {
    blocks_.push_back(std::make_unique<Bits>());
    block_ids_.push_back(block_id);
  }
  return *blocks_[it->second];
}

void MortonVoxelSet::MergeFrom(MortonVoxelSet& other) {
  for (size_t b = 0; b < other.blocks_.size(); ++b) {
    const uint64_t id = other.block_ids_[b];
    auto it = index_.find(id);
    if (it == index_.end()) {
      index_.emplace(id, blocks_.size());
      blocks_.push_back(std::move(other.blocks_[b]));
      block_ids_.push_back(id);
      continue;
    }
    Bits& into = *blocks_[it->second];
    const Bits& from = *other.blocks_[b];
    for (int w = 0; w < kWords; ++w) {
      into.free[w] |= from.free[w];
      into.occupied[w] |= from.occupied[w];
    }
  }
  other = MortonVoxelSet();
  last_ = nullptr;
}

std::vector<std::pair<uint64_t, const MortonVoxelSet::Bits*>> MortonVoxelSet::SortedBlocks() const {
  std::vector<std::pair<uint64_t, const Bits*>> sorted;
  sorted.reserve(blocks_.size());
  for (size_t b = 0; b < blocks_.size(); ++b) {
    const uint64_t id = block_ids_[b];
    const uint64_t id_mask = (uint64_t{1} << kIdBits) - 1;
    const octomap::OcTreeKey first(
        static_cast<octomap::key_type>((id & id_mask) << kBlockBits),
        static_cast<octomap::key_type>(((id >> kIdBits) & id_mask) << kBlockBits),
        static_cast<octomap::key_type>(((id >> (2 * kIdBits)) & id_mask) << kBlockBits));
    sorted.emplace_back(MortonCode(first), blocks_[b].get());
  }
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  return sorted;
}

std::vector<VoxelUpdate> MortonVoxelSet::SortedUpdates() const {
  std::vector<VoxelUpdate> updates;
  for (const auto& [base_code, bits] : SortedBlocks()) {
    for (int w = 0; w < kWords; ++w) {
      const uint64_t occupied = bits->occupied[w];
      uint64_t any = bits->free[w] | occupied;
      while (any != 0) {
        const int bit = std::countr_zero(any);
        any &= any - 1;
        const uint64_t code = base_code | (static_cast<uint64_t>(w) << 6 | bit);
        updates.push_back(code << 1 | ((occupied >> bit) & 1));
      }
    }
  }
  return updates;
}

std::vector<octomap::OcTreeKey> MortonVoxelSet::OccupiedKeys() const {
  std::vector<octomap::OcTreeKey> keys;
  for (const auto& [base_code, bits] : SortedBlocks()) {
    for (int w = 0; w < kWords; ++w) {
      uint64_t occupied = bits->occupied[w];
      while (occupied != 0) {
        const int bit = std::countr_zero(occupied);
        occupied &= occupied - 1;
        keys.push_back(KeyOfMortonCode(base_code | (static_cast<uint64_t>(w) << 6 | bit)));
      }
    }
  }
  return keys;
}

}  // namespace affmap::map_internal
