// One map's occupancy in its global frame, backed by an OctoMap OcTree: every scan is ray cast
// from its sensor origin up to a max range. The only module that includes OctoMap (this header
// does not: callers need no OctoMap headers).
// Thread-safe: InsertScan does its ray casting without the lock (on 2 threads) and applies the
// result under a short exclusive lock, so queries (shared lock) never wait for a whole
// insertion; two InsertScan calls may run at once (their apply steps take turns).
// Insertion gives the same tree as OcTree::insertPointCloud(..., discretize = true): end points
// are snapped to their voxel centres and each end voxel is ray cast once.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"

namespace affmap {

/// Settings of one map's octree.
struct OccupancyMapConfig {
  double resolution_m = 0.05;     ///< leaf size, 0.01..1
  double max_range_m = 5.0;       ///< 0.5..100; longer beams are cut (free up to the range, no hit)
  double probability_hit = 0.7;   ///< occupancy probability of a hit, in (0, 1)
  double probability_miss = 0.4;  ///< occupancy probability of a pass-through, in (0, 1)
  /// Checked once: resolution and range in bounds, probabilities in (0, 1); kInvalidValue.
  Status Validate() const;
};

/// The answer at one point.
struct OccupancyAnswer {
  enum class State { kUnknown, kFree, kOccupied } state = State::kUnknown;
  double probability = -1;  ///< occupancy probability; -1 when unknown
};

/// Name of a state: "unknown", "free" or "occupied".
const char* OccupancyStateName(OccupancyAnswer::State state);

/// A map's octree.
class OccupancyMap {
 public:
  /// An empty map; kInvalidValue when the config is not valid.
  static Result<std::unique_ptr<OccupancyMap>> Create(const OccupancyMapConfig& config);
  /// A map restored from .bt bytes (as WriteBinary or OctoMap's writeBinary made them; they
  /// hold no probabilities, so every leaf comes back saturated free or occupied).
  /// kInvalidArgument when they do not parse or their resolution differs from the config's;
  /// kTooLarge over 64 MiB of bytes or 512 MiB of estimated tree memory. The header and the
  /// whole node structure are checked before OctoMap's reader sees them (it recurses without a
  /// depth limit): no node below the leaf level, no empty inner node, the declared node count,
  /// no trailing bytes. Residual risk: a hostile file within the limits still makes the reader
  /// allocate up to about 512 MiB.
  static Result<std::unique_ptr<OccupancyMap>> FromBinary(const OccupancyMapConfig& config,
                                                          std::string_view bt_bytes);
  ~OccupancyMap();

  /// Ray casts points (map frame) from sensor_origin_map. Non-finite points and points beyond
  /// the key space (+-2^15 voxels around 0: +-1638 m at 0.05 m) are skipped; returns how many
  /// were used. kInvalidValue for a non-finite origin or one outside the key space.
  Result<size_t> InsertScan(std::span<const Eigen::Vector3f> points_map,
                            const Eigen::Vector3f& sensor_origin_map);
  /// Occupancy at a point (map frame); unknown for non-finite or out-of-space points.
  OccupancyAnswer Query(const Eigen::Vector3f& point_map) const;
  /// The OctoMap binary tree (.bt file bytes, as OcTree::writeBinaryConst writes them).
  std::string WriteBinary() const;
  /// The whole tree with every leaf's log-odds (OctoMap's full node data behind a one-line
  /// "affmap-octree 1 <resolution> <nodes>" header), for the server's own snapshots;
  /// kTooLarge when the tree has more than kMaxSnapshotNodes nodes or the bytes cannot
  /// be allocated.
  Result<std::string> WriteSnapshot() const;
  /// The most nodes a snapshot holds: under a SQLite blob's default limit (SQLITE_MAX_LENGTH,
  /// 1e9 bytes) at 5 bytes per node with room for the header.
  static constexpr size_t kMaxSnapshotNodes = 190'000'000;
  /// A map restored from WriteSnapshot bytes; kInvalidArgument when they do not parse or their
  /// resolution differs from the config's.
  static Result<std::unique_ptr<OccupancyMap>> FromSnapshot(const OccupancyMapConfig& config,
                                                            std::string_view snapshot);
  /// Centres of occupied voxels (at most max_voxels, in a fixed order: the tree's leaf order;
  /// a pruned occupied leaf is listed as each of its resolution-sized voxels).
  std::vector<Eigen::Vector3f> OccupiedVoxels(size_t max_voxels) const;
  /// Drops everything (before a rebuild).
  void Clear();
  /// Number of leaf nodes (walks the tree).
  size_t NumLeaves() const;
  /// Number of nodes, inner and leaf (kept by the tree: constant time).
  size_t NumNodes() const;
  /// The config the map was made with.
  const OccupancyMapConfig& config() const;

 private:
  struct Impl;
  explicit OccupancyMap(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace affmap
