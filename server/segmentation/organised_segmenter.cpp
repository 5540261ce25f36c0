// Region growing on an organised cloud: neighbours are grid neighbours, normals come from a
// depth-gated window of the grid, and segmenting runs on one cell per grid_step x grid_step
// pixels. No PCL here: this is the fast path.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "sdk/parallel.h"
#include "segmentation/segmentation.h"

namespace affmap {
namespace {

constexpr int32_t kNone = -1;

/// The cells of the grid: one representative pixel per step x step block.
struct CellGrid {
  int width = 0;
  int height = 0;
  int step = 1;
  std::vector<int32_t> pixel;           ///< representative pixel index per cell, or kNone
  std::vector<Eigen::Vector3f> xyz;     ///< its point (sensor frame)
  std::vector<float> gate_m;            ///< neighbour distance gate at its depth
  std::vector<Eigen::Vector3f> normal;  ///< unit normal facing the sensor; NaN when unknown
  std::vector<float> curvature;         ///< lambda_min / trace; 1 when unknown

  int index(int u, int v) const { return v * width + u; }
  bool valid(int cell) const { return pixel[cell] != kNone; }
};

float DistanceGate(float depth_m, const SegmentationConfig& config) {
  return static_cast<float>(config.neighbour_base_distance_m +
                            config.neighbour_distance_per_depth2 * depth_m * depth_m);
}

/// Fills row v of the cells: each takes the first finite pixel of its block.
void FillCellRow(const Cloud& cloud, const SegmentationConfig& config, int v, CellGrid& grid) {
  for (int u = 0; u < grid.width; ++u) {
    const int cell = grid.index(u, v);
    for (int dv = 0; dv < grid.step && grid.pixel[cell] == kNone; ++dv) {
      for (int du = 0; du < grid.step; ++du) {
        const uint32_t x = u * grid.step + du, y = v * grid.step + dv;
        if (x >= cloud.width || y >= cloud.height) continue;
        const uint32_t p = y * cloud.width + x;
        if (!IsFinitePoint(cloud.points[p])) continue;
        grid.pixel[cell] = static_cast<int32_t>(p);
        grid.xyz[cell] = cloud.points[p];
        grid.gate_m[cell] = DistanceGate(cloud.points[p].norm(), config);
        break;
      }
    }
  }
}

CellGrid BuildCells(const Cloud& cloud, const SegmentationConfig& config) {
  CellGrid grid;
  grid.step = config.grid_step_px;
  grid.width = static_cast<int>((cloud.width + grid.step - 1) / grid.step);
  grid.height = static_cast<int>((cloud.height + grid.step - 1) / grid.step);
  const size_t cells = static_cast<size_t>(grid.width) * grid.height;
  grid.pixel.assign(cells, kNone);
  grid.xyz.assign(cells, Eigen::Vector3f::Zero());
  grid.gate_m.assign(cells, 0.f);
  sdk::ForEachRowBlock(grid.height, config.threads, [&](int first_row, int end_row) {
    for (int v = first_row; v < end_row; ++v) FillCellRow(cloud, config, v, grid);
  });
  return grid;
}

/// Window half-size in cells: wider at depth, where quantisation noise dominates.
int NormalWindowRadius(float depth_m) { return 2 + (depth_m > 2.0f) + (depth_m > 3.0f); }

constexpr int kMaxWindowRadius = 4;  ///< NormalWindowRadius's largest
constexpr int kLanes = 8;            ///< neighbouring centres whose windows are summed together

/// The cells' coordinates and validity (1 or 0) as planes with kMaxWindowRadius invalid cells
/// around them (and kLanes more on the right), so that windows near the border need no checks.
struct PaddedPlanes {
  int stride = 0;
  std::vector<float> x, y, z, valid;

  explicit PaddedPlanes(const CellGrid& grid) : stride(grid.width + 2 * kMaxWindowRadius + kLanes) {
    const size_t size = static_cast<size_t>(stride) * (grid.height + 2 * kMaxWindowRadius);
    x.assign(size, 0.f), y.assign(size, 0.f), z.assign(size, 0.f), valid.assign(size, 0.f);
    for (int v = 0; v < grid.height; ++v) {
      for (int u = 0; u < grid.width; ++u) {
        const int cell = grid.index(u, v);
        const size_t i = index(u, v);
        x[i] = grid.xyz[cell].x(), y[i] = grid.xyz[cell].y(), z[i] = grid.xyz[cell].z();
        valid[i] = grid.valid(cell) ? 1.f : 0.f;
      }
    }
  }
  /// The plane index of cell (u, v); u and v may reach kMaxWindowRadius outside the grid.
  size_t index(int u, int v) const {
    return static_cast<size_t>(v + kMaxWindowRadius) * stride + (u + kMaxWindowRadius);
  }
};

/// Per lane, sums of the offsets of a window's points from its centre and of their pairwise
/// products (the upper triangle), and how many points were summed.
struct LaneMoments {
  float x[kLanes] = {}, y[kLanes] = {}, z[kLanes] = {};
  float xx[kLanes] = {}, xy[kLanes] = {}, xz[kLanes] = {};
  float yy[kLanes] = {}, yz[kLanes] = {}, zz[kLanes] = {};
  float count[kLanes] = {};
};

/// The window centres of lanes u0 .. u0 + kLanes - 1 of a row; radius -1 where there is none.
struct LaneCentres {
  float x[kLanes], y[kLanes], z[kLanes], gate2[kLanes];
  int radius[kLanes];
};

/// Sums every lane's window: the valid cells within its radius and within its gate of its
/// centre. A lane adds its cells in the order its window alone would (rows down, cells right)
/// and exact zeros (weight 0 times a finite offset) for the others, so its sums are the same
/// bits as one window's; the lanes run side by side in vector registers.
void SumWindows(const PaddedPlanes& planes, int u0, int v, const LaneCentres& c, LaneMoments& m) {
  const int radius = *std::max_element(c.radius, c.radius + kLanes);
  for (int dy = -radius; dy <= radius; ++dy) {
    const size_t row = planes.index(u0, v + dy);
    for (int dx = -radius; dx <= radius; ++dx) {
      const auto at = static_cast<size_t>(static_cast<ptrdiff_t>(row) + dx);
      const float *px = &planes.x[at], *py = &planes.y[at], *pz = &planes.z[at];
      const float* pvalid = &planes.valid[at];
      const int reach = std::max(std::abs(dx), std::abs(dy));
      for (int l = 0; l < kLanes; ++l) {
        const float ox = px[l] - c.x[l], oy = py[l] - c.y[l], oz = pz[l] - c.z[l];
        // Weights multiplied from 0/1 factors, not tested: no branch, so the loop vectorises.
        const float inside = static_cast<float>(reach <= c.radius[l]);
        const float gated = static_cast<float>(ox * ox + oy * oy + oz * oz <= c.gate2[l]);
        const float w = inside * pvalid[l] * gated;
        const float wx = w * ox, wy = w * oy, wz = w * oz;
        m.x[l] += wx, m.y[l] += wy, m.z[l] += wz;
        m.xx[l] += wx * ox, m.xy[l] += wx * oy, m.xz[l] += wx * oz;
        m.yy[l] += wy * oy, m.yz[l] += wy * oz, m.zz[l] += wz * oz;
        m.count[l] += w;  // exact: counts stay far below 2^24
      }
    }
  }
}

/// The normal and curvature of a cell from its window's moments (the PCA of the covariance).
void StoreNormal(CellGrid& grid, int cell, const LaneMoments& m, int l) {
  const int count = static_cast<int>(m.count[l]);
  if (count < 5) return;
  const Eigen::Vector3f& centre = grid.xyz[cell];
  const Eigen::Vector3f mean = Eigen::Vector3f(m.x[l], m.y[l], m.z[l]) / static_cast<float>(count);
  Eigen::Matrix3f outer;
  outer << m.xx[l], m.xy[l], m.xz[l], m.xy[l], m.yy[l], m.yz[l], m.xz[l], m.yz[l], m.zz[l];
  const Eigen::Matrix3f covariance = outer / static_cast<float>(count) - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> solver;
  solver.computeDirect(covariance);
  const Eigen::Vector3f eigenvalues = solver.eigenvalues().cwiseMax(0.f);
  const float trace = eigenvalues.sum();
  if (!(trace > 0.f)) return;
  Eigen::Vector3f normal = solver.eigenvectors().col(0);
  if (normal.dot(centre) > 0.f) normal = -normal;  // face the sensor at the origin
  grid.normal[cell] = normal;
  grid.curvature[cell] = eigenvalues(0) / trace;
}

/// Normals of the valid cells u0 .. u0 + kLanes - 1 of row v.
void ComputeNormalsOfLanes(CellGrid& grid, const PaddedPlanes& planes, int u0, int v) {
  LaneCentres centres;
  bool any = false;
  for (int l = 0; l < kLanes; ++l) {
    const int u = u0 + l;
    const bool valid = u < grid.width && grid.valid(grid.index(u, v));
    const Eigen::Vector3f centre = valid ? grid.xyz[grid.index(u, v)] : Eigen::Vector3f::Zero();
    const int radius = valid ? NormalWindowRadius(centre.z()) : -1;
    const float gate_m = valid ? grid.gate_m[grid.index(u, v)] * static_cast<float>(radius) : 0.f;
    centres.x[l] = centre.x(), centres.y[l] = centre.y(), centres.z[l] = centre.z();
    centres.radius[l] = radius;
    centres.gate2[l] = gate_m * gate_m;
    any = any || valid;
  }
  if (!any) return;
  LaneMoments moments;
  SumWindows(planes, u0, v, centres, moments);
  for (int l = 0; l < kLanes; ++l) {
    if (centres.radius[l] >= 0) StoreNormal(grid, grid.index(u0 + l, v), moments, l);
  }
}

void ComputeNormals(CellGrid& grid, int threads) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  grid.normal.assign(grid.pixel.size(), Eigen::Vector3f::Constant(nan));
  grid.curvature.assign(grid.pixel.size(), 1.f);
  const PaddedPlanes planes(grid);
  sdk::ForEachRowBlock(grid.height, threads, [&](int first_row, int end_row) {
    for (int v = first_row; v < end_row; ++v) {
      for (int u0 = 0; u0 < grid.width; u0 += kLanes) ComputeNormalsOfLanes(grid, planes, u0, v);
    }
  });
}

bool HasNormal(const CellGrid& grid, int cell) { return std::isfinite(grid.normal[cell].x()); }

bool Close(const CellGrid& grid, int a, int b) {
  const float gate = std::min(grid.gate_m[a], grid.gate_m[b]);
  return (grid.xyz[a] - grid.xyz[b]).squaredNorm() < gate * gate;
}

/// Calls visit(neighbour) for the 8 grid neighbours of a cell.
template <typename Visit>
void ForEachNeighbour(const CellGrid& grid, int cell, Visit&& visit) {
  const int u = cell % grid.width, v = cell / grid.width;
  for (int dv = -1; dv <= 1; ++dv) {
    const int y = v + dv;
    if (y < 0 || y >= grid.height) continue;
    for (int du = -1; du <= 1; ++du) {
      const int x = u + du;
      if ((du == 0 && dv == 0) || x < 0 || x >= grid.width) continue;
      visit(grid.index(x, y));
    }
  }
}

/// Cells with normals, in increasing curvature (bucketed: exact order does not matter).
std::vector<int> SeedOrder(const CellGrid& grid) {
  constexpr int kBuckets = 1024;
  std::vector<std::vector<int>> buckets(kBuckets);
  for (int cell = 0; cell < static_cast<int>(grid.pixel.size()); ++cell) {
    if (!grid.valid(cell) || !HasNormal(grid, cell)) continue;
    const int bucket =
        std::min(kBuckets - 1, static_cast<int>(grid.curvature[cell] * 4 * kBuckets));
    buckets[bucket].push_back(cell);
  }
  std::vector<int> order;
  for (auto& bucket : buckets) order.insert(order.end(), bucket.begin(), bucket.end());
  return order;
}

/// PCL-style growing: a neighbour joins when close and its normal is within the angle of the
/// current cell's; it grows the region further only when its curvature is low.
std::vector<int32_t> GrowRegions(const CellGrid& grid, const SegmentationConfig& config,
                                 int32_t& num_regions) {
  const float cos_threshold =
      static_cast<float>(std::cos(config.smoothness_angle_deg * M_PI / 180.0));
  const float curvature_threshold = static_cast<float>(config.curvature_threshold);
  std::vector<int32_t> region(grid.pixel.size(), kNone);
  std::vector<int> queue;
  num_regions = 0;
  for (int seed : SeedOrder(grid)) {
    if (region[seed] != kNone) continue;
    const int32_t id = num_regions++;
    region[seed] = id;
    queue.assign(1, seed);
    while (!queue.empty()) {
      const int current = queue.back();
      queue.pop_back();
      ForEachNeighbour(grid, current, [&](int other) {
        if (region[other] != kNone || !grid.valid(other) || !HasNormal(grid, other)) return;
        if (grid.normal[current].dot(grid.normal[other]) < cos_threshold) return;
        if (!Close(grid, current, other)) return;
        region[other] = id;
        if (grid.curvature[other] < curvature_threshold) queue.push_back(other);
      });
    }
  }
  return region;
}

/// Dissolves regions below min_size and renumbers the rest densely.
int32_t DropSmallRegions(std::vector<int32_t>& region, int32_t num_regions, int min_size) {
  std::vector<int> size(num_regions, 0);
  for (int32_t id : region) {
    if (id != kNone) ++size[id];
  }
  std::vector<int32_t> remap(num_regions, kNone);
  int32_t kept = 0;
  for (int32_t id = 0; id < num_regions; ++id) {
    if (size[id] >= min_size) remap[id] = kept++;
  }
  for (int32_t& id : region) {
    if (id != kNone) id = remap[id];
  }
  return kept;
}

/// Groups valid unassigned cells by distance alone, each group within max_radius_m of its first
/// cell (0: unbounded); groups of min_size or more become regions, smaller ones stay unassigned.
int32_t RegroupResidual(const CellGrid& grid, std::vector<int32_t>& region, int32_t num_regions,
                        int min_size, double max_radius_m) {
  if (min_size <= 0) return num_regions;
  const float max_radius_m2 = max_radius_m > 0 ? static_cast<float>(max_radius_m * max_radius_m)
                                               : std::numeric_limits<float>::infinity();
  std::vector<int> component;
  std::vector<int> queue;
  for (int seed = 0; seed < static_cast<int>(region.size()); ++seed) {
    if (region[seed] != kNone || !grid.valid(seed)) continue;
    const int32_t provisional = -2 - seed;  // marks membership of this component while growing
    region[seed] = provisional;
    component.assign(1, seed);
    queue.assign(1, seed);
    while (!queue.empty()) {
      const int current = queue.back();
      queue.pop_back();
      ForEachNeighbour(grid, current, [&](int other) {
        if (region[other] != kNone || !grid.valid(other) || !Close(grid, current, other)) return;
        if ((grid.xyz[other] - grid.xyz[seed]).squaredNorm() > max_radius_m2) return;
        region[other] = provisional;
        component.push_back(other);
        queue.push_back(other);
      });
    }
    const bool keep = static_cast<int>(component.size()) >= min_size;
    const int32_t id = keep ? num_regions++ : -2;  // -2: visited, stays unassigned
    for (int cell : component) region[cell] = id;
  }
  for (int32_t& id : region) {
    if (id < kNone) id = kNone;
  }
  return num_regions;
}

/// A cell that can give its region to a pixel: its point, squared gate and region.
struct RegionCandidate {
  Eigen::Vector3f point;
  float gate2;
  int32_t region;
};

/// The cells around cell (u, v), itself included, that have a region, in row order.
int GatherCandidates(const CellGrid& grid, const std::vector<int32_t>& region, int u, int v,
                     RegionCandidate (&out)[9]) {
  int count = 0;
  for (int cv = std::max(0, v - 1); cv <= std::min(grid.height - 1, v + 1); ++cv) {
    for (int cu = std::max(0, u - 1); cu <= std::min(grid.width - 1, u + 1); ++cu) {
      const int cell = grid.index(cu, cv);
      if (!grid.valid(cell) || region[cell] == kNone) continue;
      out[count++] = {grid.xyz[cell], grid.gate_m[cell] * grid.gate_m[cell], region[cell]};
    }
  }
  return count;
}

/// True when all candidates have the first one's region.
bool OneRegion(const RegionCandidate* candidates, int count) {
  for (int i = 1; i < count; ++i) {
    if (candidates[i].region != candidates[0].region) return false;
  }
  return true;
}

/// The candidates' one region when the point lies within any candidate's distance gate, or kNone:
/// what NearestRegion gives when every candidate has the same region, without looking further
/// once one gate holds the point.
int32_t RegionWithinAnyGate(const RegionCandidate* candidates, int count,
                            const Eigen::Vector3f& point) {
  for (int i = 0; i < count; ++i) {
    if ((candidates[i].point - point).squaredNorm() < candidates[i].gate2) {
      return candidates[0].region;
    }
  }
  return kNone;
}

/// The region of the nearest candidate within its distance gate (the first of equals), or kNone.
int32_t NearestRegion(const RegionCandidate* candidates, int count, const Eigen::Vector3f& point) {
  int32_t best = kNone;
  float best_distance2 = std::numeric_limits<float>::max();
  for (int i = 0; i < count; ++i) {
    const float d2 = (candidates[i].point - point).squaredNorm();
    if (d2 < best_distance2 && d2 < candidates[i].gate2) {
      best_distance2 = d2;
      best = candidates[i].region;
    }
  }
  return best;
}

/// Every valid pixel takes the region of the nearest of its own and the adjacent cells' points,
/// when within the distance gate. The pixels of a cell share its candidates; rows of cells are
/// split over threads.
void AssignPixels(const Cloud& cloud, const CellGrid& grid, const std::vector<int32_t>& region,
                  int threads, Segmentation& out) {
  out.point_segment.assign(cloud.size(), kNone);
  sdk::ForEachRowBlock(grid.height, threads, [&](int first_row, int end_row) {
    RegionCandidate candidates[9];
    for (int v = first_row; v < end_row; ++v) {
      for (int u = 0; u < grid.width; ++u) {
        const int count = GatherCandidates(grid, region, u, v, candidates);
        if (count == 0) continue;
        const auto assign = OneRegion(candidates, count) ? RegionWithinAnyGate : NearestRegion;
        for (int dv = 0; dv < grid.step; ++dv) {
          const uint32_t y = static_cast<uint32_t>(v * grid.step + dv);
          if (y >= cloud.height) break;
          for (int du = 0; du < grid.step; ++du) {
            const uint32_t x = static_cast<uint32_t>(u * grid.step + du);
            if (x >= cloud.width) break;
            const uint32_t p = y * cloud.width + x;
            if (!IsFinitePoint(cloud.points[p])) continue;
            out.point_segment[p] = assign(candidates, count, cloud.points[p]);
          }
        }
      }
    }
  });
}

void CollectSegments(const CellGrid& grid, const std::vector<int32_t>& region, int32_t num_regions,
                     Segmentation& out) {
  out.segment_samples.assign(num_regions, {});
  out.segment_point_counts.assign(num_regions, 0);
  for (size_t cell = 0; cell < region.size(); ++cell) {
    if (region[cell] != kNone) out.segment_samples[region[cell]].push_back(grid.pixel[cell]);
  }
  for (int32_t id : out.point_segment) {
    if (id != kNone) ++out.segment_point_counts[id];
  }
}

void ExportNormals(const Cloud& cloud, const CellGrid& grid, Segmentation& out) {
  out.normals_sensor.assign(cloud.size(), Eigen::Vector3f::Constant(std::nanf("")));
  for (size_t cell = 0; cell < grid.pixel.size(); ++cell) {
    if (grid.valid(cell)) out.normals_sensor[grid.pixel[cell]] = grid.normal[cell];
  }
}

}  // namespace

Result<Segmentation> SegmentOrganised(const Cloud& cloud, const SegmentationConfig& config) {
  if (!cloud.organised()) return Status(ErrorCode::kInvalidArgument, "cloud is not organised");
  if (Status valid = config.Validate(); !valid.ok()) return valid;
  CellGrid grid = BuildCells(cloud, config);
  ComputeNormals(grid, config.threads);
  int32_t num_regions = 0;
  std::vector<int32_t> region = GrowRegions(grid, config, num_regions);
  num_regions = DropSmallRegions(region, num_regions, config.min_segment_points);
  num_regions = RegroupResidual(grid, region, num_regions, config.min_residual_points,
                                config.max_residual_radius_m);
  Segmentation out;
  AssignPixels(cloud, grid, region, config.threads, out);
  CollectSegments(grid, region, num_regions, out);
  ExportNormals(cloud, grid, out);
  return out;
}

}  // namespace affmap
