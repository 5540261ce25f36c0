#include "map/scan_rays.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <system_error>
#include <thread>

namespace affmap::map_internal {
namespace {

/// Rays are handed to threads in chunks of this many end voxels.
constexpr size_t kChunkRays = 512;
/// Below this many end voxels one thread casts them all.
constexpr size_t kMinRaysPerThread = 4096;

/// The end voxels of the points (each once, in Morton order), and how many points were used.
std::vector<octomap::OcTreeKey> EndVoxels(const octomap::OcTree& key_space,
                                          std::span<const Eigen::Vector3f> points,
                                          size_t& points_used) {
  MortonVoxelSet ends;
  octomap::OcTreeKey previous(0, 0, 0);
  bool have_previous = false;
  points_used = 0;
  for (const Eigen::Vector3f& p : points) {
    octomap::OcTreeKey key;
    if (!KeyOfPoint(key_space, octomap::point3d(p.x(), p.y(), p.z()), key)) continue;
    ++points_used;
    if (have_previous && key == previous) continue;
    ends.InsertOccupied(key);
    previous = key;
    have_previous = true;
  }
  return ends.OccupiedKeys();
}

/// Casts the rays of one thread: chunks taken from next_chunk until none is left.
void CastRays(const octomap::OcTree& key_space, std::span<const octomap::OcTreeKey> ends,
              const octomap::point3d& origin, double max_range_m, std::atomic<size_t>& next_chunk,
              MortonVoxelSet& voxels) {
  octomap::KeyRay ray;
  for (;;) {
    const size_t begin = next_chunk.fetch_add(1) * kChunkRays;
    if (begin >= ends.size()) return;
    const size_t end = std::min(ends.size(), begin + kChunkRays);
    for (size_t i = begin; i < end; ++i) {
      // As computeDiscreteUpdate: the ray ends at the centre of the end voxel.
      const octomap::point3d p = key_space.keyToCoord(ends[i]);
      if ((p - origin).norm() <= max_range_m) {
        if (key_space.computeRayKeys(origin, p, ray)) {
          for (const octomap::OcTreeKey& key : ray) voxels.InsertFree(key);
        }
        octomap::OcTreeKey hit;
        if (key_space.coordToKeyChecked(p, hit)) voxels.InsertOccupied(hit);
      } else {
        const octomap::point3d direction = (p - origin).normalized();
        const octomap::point3d cut = origin + direction * static_cast<float>(max_range_m);
        octomap::OcTreeKey unused;
        if (KeyOfPoint(key_space, cut, unused) && key_space.computeRayKeys(origin, cut, ray)) {
          for (const octomap::OcTreeKey& key : ray) voxels.InsertFree(key);
        }
      }
    }
  }
}

}  // namespace

bool KeyOfPoint(const octomap::OcTree& key_space, const octomap::point3d& point,
                octomap::OcTreeKey& key) {
  // The key space is +-2^15 voxels around 0; coordToKeyChecked converts floor(x / res) to an
  // int before it checks, so anything much larger must be refused here.
  const double limit_voxels = 32768.0;
  for (int i = 0; i < 3; ++i) {
    const double scaled = static_cast<double>(point(i)) / key_space.getResolution();
    if (!std::isfinite(scaled) || std::fabs(scaled) > limit_voxels + 1) return false;
  }
  return key_space.coordToKeyChecked(point, key);
}

ScanUpdate CastScan(const octomap::OcTree& key_space, std::span<const Eigen::Vector3f> points_map,
                    const octomap::point3d& origin_map, double max_range_m, int num_threads) {
  ScanUpdate result;
  const std::vector<octomap::OcTreeKey> ends = EndVoxels(key_space, points_map, result.points_used);
  const size_t threads = std::clamp<size_t>(ends.size() / kMinRaysPerThread, 1,
                                            static_cast<size_t>(std::max(1, num_threads)));
  std::vector<MortonVoxelSet> voxels(threads);
  std::atomic<size_t> next_chunk{0};
  {
    std::vector<std::jthread> helpers;
    for (size_t t = 1; t < threads; ++t) {
      try {
        helpers.emplace_back(CastRays, std::cref(key_space), std::span(ends), std::cref(origin_map),
                             max_range_m, std::ref(next_chunk), std::ref(voxels[t]));
      } catch (const std::system_error&) {
        break;  // no thread to be had: the others (and this one) take its chunks
      }
    }
    CastRays(key_space, ends, origin_map, max_range_m, next_chunk, voxels[0]);
  }  // the helpers are joined here
  for (size_t t = 1; t < threads; ++t) voxels[0].MergeFrom(voxels[t]);
  result.updates = voxels[0].SortedUpdates();
  return result;
}

}  // namespace affmap::map_internal
