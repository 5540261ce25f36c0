// A set of voxel keys stored as sparse 16^3 bit blocks, read back in Morton (octree) order.
// Private to module map: used by the ray caster to deduplicate free and occupied voxels.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

// OcTreeKey.h needs <cstdint> and <cstddef> included before it.
#include <octomap/OcTreeKey.h>

namespace affmap::map_internal {

/// Morton code of a key: bit l of k[0], k[1], k[2] at bits 3l, 3l+1, 3l+2. Octree child index
/// at level l (0 = leaves) is (code >> 3l) & 7, as octomap::computeChildIdx computes it.
uint64_t MortonCode(const octomap::OcTreeKey& key);
/// The key of a Morton code.
octomap::OcTreeKey KeyOfMortonCode(uint64_t code);

/// One update of a scan: (Morton code << 1) | occupied.
using VoxelUpdate = uint64_t;

/// Voxel keys marked free and/or occupied; one instance per thread, merged at the end.
class MortonVoxelSet {
 public:
  /// Marks a voxel seen free.
  void InsertFree(const octomap::OcTreeKey& key) { Block(key).free[LocalWord(key)] |= Bit(key); }
  /// Marks a voxel seen occupied.
  void InsertOccupied(const octomap::OcTreeKey& key) {
    Block(key).occupied[LocalWord(key)] |= Bit(key);
  }
  /// Adds all marks of another set (which is left empty).
  void MergeFrom(MortonVoxelSet& other);
  /// Occupied voxels and free ones that are not occupied, sorted by Morton code.
  std::vector<VoxelUpdate> SortedUpdates() const;
  /// Keys of the occupied voxels, in Morton order.
  std::vector<octomap::OcTreeKey> OccupiedKeys() const;

 private:
  /// Blocks of 2^kBlockBits voxels a side: 16^3 keeps sparse far-field rays cheap (1 KiB per
  /// block) while one block still holds a stretch of each ray.
  static constexpr int kBlockBits = 4;
  static constexpr int kBlockMask = (1 << kBlockBits) - 1;
  static constexpr int kIdBits = 16 - kBlockBits;
  static constexpr int kWords = (1 << (3 * kBlockBits)) / 64;
  struct Bits {
    std::array<uint64_t, kWords> free{};
    std::array<uint64_t, kWords> occupied{};
  };
  static uint32_t LocalIndex(const octomap::OcTreeKey& key);
  static uint32_t LocalWord(const octomap::OcTreeKey& key) { return LocalIndex(key) >> 6; }
  static uint64_t Bit(const octomap::OcTreeKey& key) {
    return uint64_t{1} << (LocalIndex(key) & 63);
  }
  static uint64_t BlockId(const octomap::OcTreeKey& key) {
    return static_cast<uint64_t>(key[0] >> kBlockBits) |
           static_cast<uint64_t>(key[1] >> kBlockBits) << kIdBits |
           static_cast<uint64_t>(key[2] >> kBlockBits) << (2 * kIdBits);
  }
  Bits& Block(const octomap::OcTreeKey& key) {
    const uint64_t id = BlockId(key);
    if (id != last_id_ || last_ == nullptr) last_ = &FindOrAdd(id);
    last_id_ = id;
    return *last_;
  }
  Bits& FindOrAdd(uint64_t block_id);
  /// (Morton code of the block's first voxel, block) pairs sorted by code.
  std::vector<std::pair<uint64_t, const Bits*>> SortedBlocks() const;

  std::unordered_map<uint64_t, size_t> index_;  ///< block id -> position in blocks_
  std::vector<std::unique_ptr<Bits>> blocks_;
  std::vector<uint64_t> block_ids_;
  uint64_t last_id_ = 0;
  Bits* last_ = nullptr;
};

}  // namespace affmap::map_internal
