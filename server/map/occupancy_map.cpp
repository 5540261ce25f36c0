#include "map/occupancy_map.h"

#include <bit>
#include <cmath>
#include <exception>
#include <mutex>
#include <shared_mutex>
#include <sstream>

#include "map/batch_octree.h"
#include "map/bt_format.h"
#include "map/scan_rays.h"

namespace affmap {
namespace {

using map_internal::BatchOcTree;

/// Threads that cast the rays of one scan.
constexpr int kRayThreads = 2;

octomap::point3d ToOctomap(const Eigen::Vector3f& p) { return {p.x(), p.y(), p.z()}; }

bool InOpenUnitInterval(double p) { return p > 0 && p < 1; }

}  // namespace

struct OccupancyMap::Impl {
  explicit Impl(const OccupancyMapConfig& map_config)
      : config(map_config), key_space(map_config.resolution_m), tree(map_config.resolution_m) {
    tree.setProbHit(config.probability_hit);
    tree.setProbMiss(config.probability_miss);
  }

  const OccupancyMapConfig config;
  /// An empty tree of the same resolution, only ever read: its key maths and ray casting run
  /// without the lock while another thread changes `tree`.
  const octomap::OcTree key_space;
  mutable std::shared_mutex mutex;
  BatchOcTree tree;  ///< guarded by mutex
};

Status OccupancyMapConfig::Validate() const {
  if (!(resolution_m >= 0.01 && resolution_m <= 1)) {
    return {ErrorCode::kInvalidValue, "resolution_m must be within 0.01..1"};
  }
  if (!(max_range_m >= 0.5 && max_range_m <= 100)) {
    return {ErrorCode::kInvalidValue, "max_range_m must be within 0.5..100"};
  }
  if (!InOpenUnitInterval(probability_hit) || !InOpenUnitInterval(probability_miss)) {
    return {ErrorCode::kInvalidValue, "probability_hit and probability_miss must be in (0, 1)"};
  }
  return Status::Ok();
}

const char* OccupancyStateName(OccupancyAnswer::State state) {
  switch (state) {
    case OccupancyAnswer::State::kFree:
      return "free";
    case OccupancyAnswer::State::kOccupied:
      return "occupied";
    case OccupancyAnswer::State::kUnknown:
      break;
  }
  return "unknown";
}

OccupancyMap::OccupancyMap(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OccupancyMap::~OccupancyMap() = default;

Result<std::unique_ptr<OccupancyMap>> OccupancyMap::Create(const OccupancyMapConfig& config) {
  Status valid = config.Validate();
  if (!valid.ok()) return valid;
  return std::unique_ptr<OccupancyMap>(new OccupancyMap(std::make_unique<Impl>(config)));
}

Result<std::unique_ptr<OccupancyMap>> OccupancyMap::FromBinary(const OccupancyMapConfig& config,
                                                               std::string_view bt_bytes) {
  Status valid = config.Validate();
  if (!valid.ok()) return valid;
  if (bt_bytes.size() > map_internal::kMaxBtBytes) {
    return Result<std::unique_ptr<OccupancyMap>>(
        ErrorCode::kTooLarge,
        "octomap .bt: over " + std::to_string(map_internal::kMaxBtBytes) + " bytes");
  }
  Result<map_internal::BtHeader> header = map_internal::ParseBtHeader(bt_bytes);
  if (!header.ok()) return header.status();
  // The writer prints the resolution with 6 significant digits.
  if (std::fabs(header->resolution_m - config.resolution_m) > 1e-5 * config.resolution_m) {
    return Result<std::unique_ptr<OccupancyMap>>(
        ErrorCode::kInvalidArgument,
        "octomap .bt: resolution " + std::to_string(header->resolution_m) +
            " differs from the map's " + std::to_string(config.resolution_m));
  }
  const std::string_view data = bt_bytes.substr(header->data_offset);
  Status checked = map_internal::CheckBtData(data, header->num_nodes);
  if (!checked.ok()) return checked;
  try {
    // OctoMap's readBinary would parse the header again (and log to stderr); the node data
    // go to its readBinaryData, which needs a fresh tree of the right resolution.
    auto impl = std::make_unique<Impl>(config);
    if (header->num_nodes > 0) {
      std::istringstream in{std::string(data)};
      impl->tree.readBinaryData(in);
      if (!in || impl->tree.size() != header->num_nodes) {
        return Result<std::unique_ptr<OccupancyMap>>(ErrorCode::kInvalidArgument,
                                                     "octomap .bt: OctoMap refused the tree");
      }
    }
    return std::unique_ptr<OccupancyMap>(new OccupancyMap(std::move(impl)));
  } catch (const std::exception& e) {
    return Result<std::unique_ptr<OccupancyMap>>(
        ErrorCode::kInvalidArgument, std::string("octomap .bt: reading failed: ") + e.what());
  }
}

Result<size_t> OccupancyMap::InsertScan(std::span<const Eigen::Vector3f> points_map,
                                        const Eigen::Vector3f& sensor_origin_map) {
  const octomap::point3d origin = ToOctomap(sensor_origin_map);
  octomap::OcTreeKey origin_key;
  if (!map_internal::KeyOfPoint(impl_->key_space, origin, origin_key)) {
    return Result<size_t>(ErrorCode::kInvalidValue,
                          "the sensor origin is not finite or outside the map's key space");
  }
  try {
    map_internal::ScanUpdate update = map_internal::CastScan(
        impl_->key_space, points_map, origin, impl_->config.max_range_m, kRayThreads);
    std::unique_lock lock(impl_->mutex);
    impl_->tree.ApplyUpdates(update.updates);
    return update.points_used;
  } catch (const std::exception& e) {  // bad_alloc: the sets of a huge scan
    return Result<size_t>(ErrorCode::kInternal,
                          std::string("inserting the scan failed: ") + e.what());
  }
}

OccupancyAnswer OccupancyMap::Query(const Eigen::Vector3f& point_map) const {
  octomap::OcTreeKey key;
  if (!map_internal::KeyOfPoint(impl_->key_space, ToOctomap(point_map), key)) return {};
  std::shared_lock lock(impl_->mutex);
  const octomap::OcTreeNode* node = impl_->tree.search(key);
  if (node == nullptr) return {};
  OccupancyAnswer answer;
  answer.state = impl_->tree.isNodeOccupied(node) ? OccupancyAnswer::State::kOccupied
                                                  : OccupancyAnswer::State::kFree;
  answer.probability = node->getOccupancy();
  return answer;
}

std::string OccupancyMap::WriteBinary() const {
  std::shared_lock lock(impl_->mutex);
  std::ostringstream out;
  out << map_internal::BtHeaderText(impl_->tree.size(), impl_->tree.getResolution());
  impl_->tree.writeBinaryData(out);
  return std::move(out).str();
}

namespace {
constexpr std::string_view kSnapshotMagic = "affmap-octree 1 ";
/// OctoMap's full node data: per node its float log-odds and one byte of child bits, then its
/// children depth first.
constexpr size_t kSnapshotNodeBytes = sizeof(float) + 1;
constexpr int kMaxTreeDepth = 16;
/// Bytes of a snapshot's header line at most (magic, resolution, node count).
constexpr size_t kMaxSnapshotHeaderBytes = 128;
/// A snapshot's bytes at most. The node count is also checked against the data's length, so the
/// cap bounds nothing the bytes in memory do not; a lower one refused the snapshots of real maps
/// (35 million nodes after 1,640 of bench/scale's scans).
constexpr size_t kMaxSnapshotBytes =
    kMaxSnapshotHeaderBytes + OccupancyMap::kMaxSnapshotNodes * kSnapshotNodeBytes;

/// Walks the node data without recursion before OctoMap's reader (which recurses without a
/// limit and reads past the end) sees them: exactly num_nodes nodes, none below the leaf level,
/// no bytes left over.
Status CheckSnapshotData(std::string_view data, size_t num_nodes) {
  const Status bad(ErrorCode::kInvalidArgument, "octree snapshot: the node data do not parse");
  if (num_nodes > OccupancyMap::kMaxSnapshotNodes ||
      data.size() != num_nodes * kSnapshotNodeBytes) {
    return bad;
  }
  std::vector<int> children_left;  // per open depth: children still to read
  for (size_t node = 0; node < num_nodes; ++node) {
    while (!children_left.empty() && children_left.back() == 0) children_left.pop_back();
    if (node > 0 && children_left.empty()) return bad;  // a second root
    if (!children_left.empty()) --children_left.back();
    const auto bits = static_cast<unsigned char>(data[node * kSnapshotNodeBytes + sizeof(float)]);
    const int children = std::popcount(static_cast<unsigned>(bits));
    if (children > 0 && static_cast<int>(children_left.size()) >= kMaxTreeDepth) return bad;
    children_left.push_back(children);
  }
  while (!children_left.empty() && children_left.back() == 0) children_left.pop_back();
  return children_left.empty() ? Status::Ok() : bad;
}
}  // namespace

namespace {
/// An output stream buffer that appends to a string, so that a snapshot of hundreds of
/// megabytes is written into memory reserved once instead of a buffer regrown by copying.
class StringSink : public std::streambuf {
 public:
  explicit StringSink(std::string& out) : out_(out) {}

 protected:
  int_type overflow(int_type c) override {
    if (!traits_type::eq_int_type(c, traits_type::eof()))
      out_.push_back(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* data, std::streamsize count) override {
    out_.append(data, static_cast<size_t>(count));
    return count;
  }

 private:
  std::string& out_;
};
}  // namespace

Result<std::string> OccupancyMap::WriteSnapshot() const {
  std::shared_lock lock(impl_->mutex);
  if (impl_->tree.size() > kMaxSnapshotNodes) {
    return Status(ErrorCode::kTooLarge, "the octree has " + std::to_string(impl_->tree.size()) +
                                            " nodes, more than a snapshot holds (" +
                                            std::to_string(kMaxSnapshotNodes) + ")");
  }
  std::ostringstream header;
  header.precision(17);
  header << kSnapshotMagic << impl_->tree.getResolution() << " " << impl_->tree.size() << "\n";
  std::string snapshot = std::move(header).str();
  snapshot.reserve(snapshot.size() + impl_->tree.size() * kSnapshotNodeBytes);
  StringSink sink(snapshot);
  std::ostream out(&sink);
  if (impl_->tree.size() > 0) impl_->tree.writeData(out);  // a failed append sets badbit
  if (!out) return Status(ErrorCode::kTooLarge, "the octree snapshot could not be written");
  return snapshot;
}

Result<std::unique_ptr<OccupancyMap>> OccupancyMap::FromSnapshot(const OccupancyMapConfig& config,
                                                                 std::string_view snapshot) {
  using MapResult = Result<std::unique_ptr<OccupancyMap>>;
  Status valid = config.Validate();
  if (!valid.ok()) return valid;
  const size_t newline = snapshot.find('\n');
  if (snapshot.substr(0, kSnapshotMagic.size()) != kSnapshotMagic || newline == std::string::npos ||
      newline >= kMaxSnapshotHeaderBytes || snapshot.size() > kMaxSnapshotBytes) {
    return MapResult(ErrorCode::kInvalidArgument, "octree snapshot: not an affmap-octree 1 file");
  }
  std::istringstream header{
      std::string(snapshot.substr(kSnapshotMagic.size(), newline - kSnapshotMagic.size()))};
  double resolution_m = 0;
  size_t num_nodes = 0;
  if (!(header >> resolution_m >> num_nodes) ||
      std::fabs(resolution_m - config.resolution_m) > 1e-9 * config.resolution_m) {
    return MapResult(ErrorCode::kInvalidArgument,
                     "octree snapshot: bad header or a resolution other than the map's");
  }
  if (Status checked = CheckSnapshotData(snapshot.substr(newline + 1), num_nodes); !checked.ok()) {
    return checked;
  }
  try {
    auto impl = std::make_unique<Impl>(config);
    if (num_nodes > 0) {
      std::istringstream in{std::string(snapshot.substr(newline + 1))};
      impl->tree.readData(in);
      if (!in || impl->tree.size() != num_nodes) {
        return MapResult(ErrorCode::kInvalidArgument,
                         "octree snapshot: the node data do not parse");
      }
    }
    return std::unique_ptr<OccupancyMap>(new OccupancyMap(std::move(impl)));
  } catch (const std::exception& e) {
    return MapResult(ErrorCode::kInvalidArgument, std::string("octree snapshot: ") + e.what());
  }
}

std::vector<Eigen::Vector3f> OccupancyMap::OccupiedVoxels(size_t max_voxels) const {
  std::vector<Eigen::Vector3f> centres;
  std::shared_lock lock(impl_->mutex);
  const BatchOcTree& tree = impl_->tree;
  const unsigned depth_max = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (centres.size() >= max_voxels) break;
    if (!tree.isNodeOccupied(*it)) continue;
    // A pruned leaf stands for side^3 voxels: list each of them.
    const unsigned side = 1u << (depth_max - it.getDepth());
    const octomap::OcTreeKey node_key = it.getKey();
    octomap::OcTreeKey first;
    for (int i = 0; i < 3; ++i)
      first[i] = static_cast<octomap::key_type>(node_key[i] & ~(side - 1));
    for (unsigned dz = 0; dz < side && centres.size() < max_voxels; ++dz) {
      for (unsigned dy = 0; dy < side && centres.size() < max_voxels; ++dy) {
        for (unsigned dx = 0; dx < side && centres.size() < max_voxels; ++dx) {
          const octomap::OcTreeKey key(first[0] + dx, first[1] + dy, first[2] + dz);
          const octomap::point3d c = tree.keyToCoord(key);
          centres.emplace_back(c.x(), c.y(), c.z());
        }
      }
    }
  }
  return centres;
}

void OccupancyMap::Clear() {
  std::unique_lock lock(impl_->mutex);
  impl_->tree.clear();
}

size_t OccupancyMap::NumLeaves() const {
  std::shared_lock lock(impl_->mutex);
  return impl_->tree.getNumLeafNodes();
}

size_t OccupancyMap::NumNodes() const {
  std::shared_lock lock(impl_->mutex);
  return impl_->tree.size();
}

const OccupancyMapConfig& OccupancyMap::config() const { return impl_->config; }

}  // namespace affmap
