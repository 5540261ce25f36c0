#include "object_hypotheses.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "grouping_model.h"
#include "occupancy_grid.h"
#include "sdk/parallel.h"
#include "segment_outline.h"
#include "segment_pairs.h"
#include "segment_relations.h"
#include "view_visibility.h"

namespace affmap::plugins {
namespace {

constexpr float kUprightMaxNormalZ = 0.5f;  ///< |normal z| under this: an upright part
constexpr int kDirections[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};  // front, left, back, right

/// True when the vertical plane `piece` lies in the plane of `wall`: normals within about 11
/// degrees, its centroid at most tolerance_m from the wall's plane and within the wall's extent
/// from above grown by margin_m (a piece of wall seen between a table's legs).
bool LiesInWall(const SegmentStats& piece, const SegmentStats& wall, float tolerance_m,
                float margin_m) {
  if (std::abs(piece.pca_normal.dot(wall.pca_normal)) < 0.98f) return false;
  if (std::abs((piece.centroid - wall.centroid).dot(wall.pca_normal)) > tolerance_m) return false;
  const Eigen::Vector2f c = piece.centroid.head<2>();
  return (c.array() >= wall.min.head<2>().array() - margin_m).all() &&
         (c.array() <= wall.max.head<2>().array() + margin_m).all();
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void Join(int a, int b) { parent[Find(a)] = Find(b); }
};

/// Free travels (metres) to the nearest blocker of any kind and to the nearest that is no likely
/// piece of the moved object.
struct Gaps {
  float any_m = INFINITY, foreign_m = INFINITY;
};

struct Footprint {
  float long_m = 0, short_m = 0;
};

/// The values' range with trim_fraction of them cut off at each end (stray points of other
/// objects in a segment, depth-edge outliers). Reorders values.
std::pair<float, float> TrimmedRange(std::vector<float>& values, float trim_fraction) {
  const size_t n = values.size();
  const size_t cut =
      std::min((n - 1) / 2, static_cast<size_t>(trim_fraction * static_cast<float>(n)));
  std::nth_element(values.begin(), values.begin() + cut, values.end());
  const float low = values[cut];
  // Everything after position cut is at least low: the upper cut lies among those.
  const auto upper_part = values.begin() + static_cast<ptrdiff_t>(std::min(cut + 1, n - 1 - cut));
  std::nth_element(upper_part, values.begin() + (n - 1 - cut), values.end());
  return {low, values[n - 1 - cut]};
}

/// A vertical plane's length along the floor: the range of the middle 94 % of its points along
/// the plane's horizontal axis, divided by 0.94 (the whole length, were they spread evenly), so
/// that stray points do not lengthen it.
float PlaneLength(const affmap_segmented_view& view, uint32_t s, const SegmentStats& stats) {
  const Eigen::Vector2f axis =
      Eigen::Vector2f(-stats.pca_normal.y(), stats.pca_normal.x()).normalized();
  const uint32_t first = view.segment_offsets[s], last = view.segment_offsets[s + 1];
  if (first == last) return 0;
  std::vector<float> along(last - first);
  for (uint32_t i = first; i < last; ++i) {
    along[i - first] = axis.dot(SegmentPoint(view, view.segment_points[i]).head<2>());
  }
  constexpr float kTrimFraction = 0.03f;
  const auto [low, high] = TrimmedRange(along, kTrimFraction);
  return (high - low) / (1 - 2 * kTrimFraction);
}

/// Segment s's role by its own shape: floor, wall (a vertical plane reaching high, spanning much
/// height or long) or movable.
SegmentRole RoleOf(const affmap_segmented_view& view, uint32_t s, const SegmentStats& stats,
                   const HypothesisConfig& config) {
  if (stats.max.z() < config.ignore_below_z_m) return SegmentRole::kFloor;
  if (stats.horizontal() && stats.centroid.z() < config.floor_max_z_m) return SegmentRole::kFloor;
  if (stats.centroid.z() < config.floor_max_centroid_z_m) return SegmentRole::kFloor;
  if (!stats.vertical_plane()) return SegmentRole::kMovable;
  const float span_z = stats.max.z() - stats.min.z();
  if (stats.max.z() > config.wall_min_top_z_m || span_z > config.wall_min_span_z_m ||
      PlaneLength(view, s, stats) > config.wall_min_length_m) {
    return SegmentRole::kWall;
  }
  return SegmentRole::kMovable;
}

/// The minimal-area rectangle (sides in metres) holding the points but trim_fraction of them at
/// each end of each axis.
Footprint MinimalRectangle(const std::vector<Eigen::Vector2f>& points, float trim_fraction) {
  if (points.empty()) return Footprint{};
  Footprint best{INFINITY, INFINITY};
  float best_area = INFINITY;
  std::vector<float> along(points.size()), across(points.size());
  for (int step = 0; step < 30; ++step) {
    const float yaw = static_cast<float>(step * M_PI / 60.0);  // 0 .. 87 degrees
    const Eigen::Vector2f axis(std::cos(yaw), std::sin(yaw)), normal(-axis.y(), axis.x());
    for (size_t i = 0; i < points.size(); ++i) {
      along[i] = points[i].dot(axis);
      across[i] = points[i].dot(normal);
    }
    const auto [min_a, max_a] = TrimmedRange(along, trim_fraction);
    const auto [min_b, max_b] = TrimmedRange(across, trim_fraction);
    const float area = (max_a - min_a) * (max_b - min_b);
    if (area < best_area) {
      best_area = area;
      best = {std::max(max_a - min_a, max_b - min_b), std::min(max_a - min_a, max_b - min_b)};
    }
  }
  return best;
}

class HypothesisBuilder {
 public:
  HypothesisBuilder(const affmap_segmented_view& view, const std::vector<SegmentStats>& stats,
                    const ProfileLimits& limits, const HypothesisConfig& config)
      : stats_(stats),
        limits_(limits),
        config_(config),
        voxels_(VoxeliseSegments(view, config.voxel_m)),
        grid_(voxels_),
        view_(view),
        slab_layers_(static_cast<int>(std::ceil(config.slab_thickness_m / config.voxel_m))) {}

  /// The learned grouping's training rows: the nearby movable pairs whose segments both have an
  /// object (segment_object_id > 0), and whether it is the same one.
  GroupingPairRows TrainingPairs(const std::vector<uint32_t>& segment_object_id) {
    if (segment_object_id.size() != stats_.size()) {
      throw std::invalid_argument("one object id per segment expected");
    }
    AssignRoles();
    std::vector<std::pair<uint32_t, uint32_t>> support;
    const auto adjacent = AdjacentPairs(grid_, stats_.size());
    UnionFind rules = RuleComponents(adjacent, support);
    const auto [pairs, rows] = PairRows(rules, adjacent, config_.pair_max_gap_m);
    GroupingPairRows out;
    std::vector<Eigen::Index> kept;
    for (size_t i = 0; i < pairs.size(); ++i) {
      const uint32_t a = segment_object_id[pairs[i].a], b = segment_object_id[pairs[i].b];
      if (a == 0 || b == 0) continue;
      kept.push_back(static_cast<Eigen::Index>(i));
      out.same_object.push_back(a == b ? 1 : 0);
    }
    out.features = rows(kept, Eigen::all);
    return out;
  }

  ViewHypotheses Build() {
    visibility_.emplace(view_, config_.threads);
    AssignRoles();
    CollectOutlines();
    GroupSegments();
    CollectCells();
    std::vector<bool> movable_surface(stats_.size());
    for (uint32_t s = 0; s < stats_.size(); ++s) movable_surface[s] = MovableSurface(s);
    surface_layers_ = SurfaceLayers(grid_, movable_surface, out_.segment_object);
    // Largest objects first, so that the threads finish together instead of one taking the
    // floor or a table at the end while the others wait.
    std::vector<int> by_size(out_.objects.size());
    std::iota(by_size.begin(), by_size.end(), 0);
    std::stable_sort(by_size.begin(), by_size.end(), [this](int a, int b) {
      return out_.objects[a].num_cells > out_.objects[b].num_cells;
    });
    sdk::ForEachIndex(by_size.size(), config_.threads, [&](size_t i) {
      const int o = by_size[i];
      MeasureFootprint(o);
      if (!out_.objects[o].is_static) MeasureEvidence(o);
    });
    return std::move(out_);
  }

 private:
  bool Movable(uint32_t s) const { return out_.roles[s] == SegmentRole::kMovable; }
  bool MovableSurface(uint32_t s) const { return Movable(s) && stats_[s].horizontal(); }

  /// Each segment's role before grouping: floor, wall or movable. A vertical plane lying in a
  /// wall's plane is wall too (the pieces of a wall that furniture cuts up).
  void AssignRoles() {
    out_.roles.resize(stats_.size());
    std::vector<uint32_t> walls;
    for (uint32_t s = 0; s < stats_.size(); ++s) {
      out_.roles[s] = RoleOf(view_, s, stats_[s], config_);
      if (out_.roles[s] == SegmentRole::kWall) walls.push_back(s);
    }
    for (uint32_t s = 0; s < stats_.size(); ++s) {
      if (out_.roles[s] != SegmentRole::kMovable || !stats_[s].vertical_plane()) continue;
      const bool in_wall = std::any_of(walls.begin(), walls.end(), [&](uint32_t w) {
        return LiesInWall(stats_[s], stats_[w], config_.wall_plane_tolerance_m,
                          config_.wall_piece_margin_m);
      });
      if (in_wall) out_.roles[s] = SegmentRole::kWall;
    }
  }

  void JoinLegsToSurfaces(UnionFind& components) const {
    for (uint32_t leg = 0; leg < stats_.size(); ++leg) {
      if (!Movable(leg)) continue;
      for (uint32_t surface = 0; surface < stats_.size(); ++surface) {
        if (surface != leg && Movable(surface) && IsLegUnder(stats_[leg], stats_[surface])) {
          components.Join(leg, surface);
        }
      }
    }
  }

  /// The rule-based grouping: joins adjacent movable segments the rules take for parts of one
  /// object, and lists as (lower, upper) in support the contacts where one rests on the other,
  /// posts the rules join to their seats included (a contact inside one final object is no
  /// support).
  UnionFind RuleComponents(std::span<const std::pair<uint32_t, uint32_t>> adjacent,
                           std::vector<std::pair<uint32_t, uint32_t>>& support) const {
    UnionFind components(stats_.size());
    for (auto [a, b] : adjacent) {
      if (!Movable(a) || !Movable(b)) continue;
      const float tolerance = config_.stack_tolerance_m;
      if (PassesThroughSurface(stats_[a], stats_[b], tolerance) ||
          PassesThroughSurface(stats_[b], stats_[a], tolerance)) {
        continue;
      }
      const int order =
          StackOrder(stats_[a], stats_[b], config_.stack_tolerance_m, config_.surface_step_m);
      if (order == 0) {
        components.Join(a, b);
        continue;
      }
      const uint32_t lower = order > 0 ? a : b, upper = order > 0 ? b : a;
      const float bar_width_m = limits_.grip_max_width_m;
      const bool frame = IsPostOnRim(stats_[lower], stats_[upper], bar_width_m) ||
                         IsCrossbarOnPost(stats_[lower], stats_[upper], bar_width_m);
      const bool rests = IsSupportContact(stats_[lower], stats_[upper]);
      // A post's contact on its seat is kept as support too: the learned grouping may part the
      // two again, and then the upper one rests on the lower (a can at a table's rim the rules
      // took for a post). A horizontal part over upright ones (a top, a flat crossbar) is not:
      // parted, it is a table top over a chair's back, no load of the chair.
      if (rests) support.emplace_back(lower, upper);
      if (frame || !rests) components.Join(a, b);  // a frame (a backrest on its seat) or a top
    }
    JoinLegsToSurfaces(components);
    return components;
  }

  /// The nearby movable pairs (bounding boxes at most max_gap_m apart) and their features.
  std::pair<std::vector<SegmentPair>, Eigen::MatrixXf> PairRows(
      UnionFind& rules, std::span<const std::pair<uint32_t, uint32_t>> adjacent,
      float max_gap_m) const {
    std::vector<bool> movable(stats_.size());
    for (uint32_t s = 0; s < stats_.size(); ++s) movable[s] = Movable(s);
    std::vector<SegmentPair> pairs = NearbyPairs(stats_, movable, max_gap_m);
    const std::vector<Eigen::Vector3f> mean_rgb = SegmentMeanColours(view_);
    const PairContext context{stats_, mean_rgb, config_.stack_tolerance_m, config_.surface_step_m,
                              limits_.grip_max_width_m};
    using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    RowMajor rows(static_cast<Eigen::Index>(pairs.size()),
                  static_cast<Eigen::Index>(PairFeatureNames().size()));
    for (size_t i = 0; i < pairs.size(); ++i) {
      const auto key = std::pair(pairs[i].a, pairs[i].b);
      const bool touching = std::binary_search(adjacent.begin(), adjacent.end(), key);
      const bool joined = rules.Find(pairs[i].a) == rules.Find(pairs[i].b);
      PairFeatures(context, pairs[i], touching, joined,
                   rows.row(static_cast<Eigen::Index>(i)).data());
    }
    return {std::move(pairs), Eigen::MatrixXf(rows)};
  }

  /// The pairs of horizontal movable surfaces one over the other: the lower one's centroid under
  /// the upper one's outline from above and more than surface_under_surface_m lower. A chair's
  /// seat or a box under a table top are other objects; a shelf under a desk's top, or a
  /// trolley's two tiers, would be parted too. After CollectOutlines.
  std::vector<SegmentPair> SurfacesOverSurfaces() const {
    assert(outlines_.size() == stats_.size());
    std::vector<uint32_t> surfaces;
    for (uint32_t s = 0; s < stats_.size(); ++s) {
      if (MovableSurface(s)) surfaces.push_back(s);
    }
    std::vector<SegmentPair> apart;
    for (uint32_t upper : surfaces) {
      for (uint32_t lower : surfaces) {
        if (upper == lower) continue;
        const float drop_m = stats_[upper].centroid.z() - stats_[lower].centroid.z();
        if (drop_m > config_.surface_under_surface_m &&
            OutlineContains(outlines_[upper], stats_[lower].centroid.head<2>())) {
          apart.push_back({std::min(upper, lower), std::max(upper, lower)});
        }
      }
    }
    return apart;
  }

  /// The learned grouping, and the nearby pairs the model gives likely_piece_min_probability or
  /// more, linked or not (CollectLikelyPieces keeps those left in two objects).
  struct LearnedGrouping {
    UnionFind components;
    std::vector<SegmentPair> likely_pairs;
  };

  /// The learned grouping: average linkage on the model's probabilities of the nearby pairs.
  LearnedGrouping LearnedComponents(UnionFind& rules,
                                    std::span<const std::pair<uint32_t, uint32_t>> adjacent) {
    const GroupingModel& model = *config_.grouping_model;
    const auto [pairs, rows] = PairRows(rules, adjacent, model.max_gap_m());
    LearnedGrouping learned{UnionFind(stats_.size()), {}};
    if (pairs.empty()) return learned;
    const Eigen::VectorXf probabilities = model.Predict(rows);
    for (size_t i = 0; i < pairs.size(); ++i) {
      if (probabilities[static_cast<Eigen::Index>(i)] >= config_.likely_piece_min_probability) {
        learned.likely_pairs.push_back(pairs[i]);
      }
    }
    const std::vector<SegmentPair> apart = SurfacesOverSurfaces();
    const std::vector<int> cluster = AverageLinkage(
        stats_.size(), pairs, std::span<const float>(probabilities.data(), pairs.size()),
        model.link_threshold(), apart);
    for (uint32_t s = 0; s < stats_.size(); ++s) {
      learned.components.Join(static_cast<int>(s), cluster[s]);
    }
    return learned;
  }

  void GroupSegments() {
    std::vector<std::pair<uint32_t, uint32_t>> support;  // (lower, upper)
    const auto adjacent = AdjacentPairs(grid_, stats_.size());
    UnionFind components = RuleComponents(adjacent, support);
    std::vector<SegmentPair> likely_pairs;
    if (config_.grouping_model != nullptr) {
      LearnedGrouping learned = LearnedComponents(components, adjacent);
      components = std::move(learned.components);
      likely_pairs = std::move(learned.likely_pairs);
    }
    std::unordered_map<int, int> object_of_root;
    out_.segment_object.assign(stats_.size(), -1);
    for (uint32_t s = 0; s < stats_.size(); ++s) {
      const int root = Movable(s) ? components.Find(s) : -1 - static_cast<int>(s);
      auto [it, inserted] = object_of_root.try_emplace(root, static_cast<int>(out_.objects.size()));
      if (inserted) {
        out_.objects.emplace_back();
        out_.objects.back().is_static = !Movable(s);
      }
      out_.segment_object[s] = it->second;
      out_.objects[it->second].segments.push_back(s);
    }
    supporters_.assign(out_.objects.size(), {});
    load_.assign(out_.objects.size(), {});
    CollectLikelyPieces(likely_pairs);
    extents_ = ObjectExtents();
    const std::vector<Eigen::AlignedBox3f>& extents = extents_;
    // Per upper object: the area its contacts share with it from above, and what they are on.
    std::map<int, std::pair<float, std::set<int>>> contacts;
    for (auto [lower, upper] : support) {
      const int lo = out_.segment_object[lower], up = out_.segment_object[upper];
      if (lo == up || !RestsAtTop(stats_[lower], extents[up])) continue;
      auto& [area_m2, lowers] = contacts[up];
      area_m2 += OverlapAreaXy(stats_[lower].min, stats_[lower].max, extents[up]);
      lowers.insert(lo);
    }
    for (const auto& [up, carried] : contacts) {
      const Eigen::AlignedBox3f& upper = extents[up];
      const float own_m2 = OverlapAreaXy(upper.min(), upper.max(), upper);
      if (carried.first < config_.min_carried_share * own_m2) continue;
      for (int lo : carried.second) {
        supporters_[up].insert(lo);
        load_[lo].insert(up);
      }
    }
    for (size_t o = 0; o < out_.objects.size(); ++o) {
      out_.objects[o].num_supporters = static_cast<int>(supporters_[o].size());
      out_.objects[o].num_load = static_cast<int>(load_[o].size());
    }
  }

  /// For each segment, the other objects the pair model takes it for a likely piece of: those
  /// holding a segment it pairs with at likely_piece_min_probability or more.
  void CollectLikelyPieces(std::span<const SegmentPair> likely_pairs) {
    likely_piece_of_.assign(stats_.size(), {});
    for (const SegmentPair& pair : likely_pairs) {
      const int object_a = out_.segment_object[pair.a], object_b = out_.segment_object[pair.b];
      if (object_a == object_b) continue;
      likely_piece_of_[pair.a].push_back(object_b);
      likely_piece_of_[pair.b].push_back(object_a);
    }
  }

  /// True when the pair model takes segment s for a likely piece of object o.
  bool LikelyPieceOf(uint32_t s, int o) const {
    const std::vector<int>& objects = likely_piece_of_[s];
    return std::find(objects.begin(), objects.end(), o) != objects.end();
  }

  /// Each object's bounding box (base frame, metres).
  std::vector<Eigen::AlignedBox3f> ObjectExtents() const {
    std::vector<Eigen::AlignedBox3f> extents(out_.objects.size());
    for (size_t o = 0; o < out_.objects.size(); ++o) {
      for (uint32_t s : out_.objects[o].segments) {
        extents[o].extend(stats_[s].min);
        extents[o].extend(stats_[s].max);
      }
    }
    return extents;
  }

  /// True when an object of this extent may rest on a lower segment as the spec has it: its
  /// lowest point is at the segment's top (within stack_tolerance_m and support_tolerance_m),
  /// not below it (a table standing on its legs over a box under its top).
  bool RestsAtTop(const SegmentStats& lower, const Eigen::AlignedBox3f& upper_extent) const {
    const float tolerance_m = config_.stack_tolerance_m + limits_.support_tolerance_m;
    return upper_extent.min().z() >= lower.max.z() - tolerance_m;
  }

  /// The area (m^2) seen from above that the box [min, max] shares with an object's extent, both
  /// grown by half a voxel on every side (so that a face seen edge-on still has an area). An
  /// object rests on what it touches only when its contacts' areas sum to min_carried_share of
  /// its own (all contacts together: a board across two boxes would rest on both): a table top
  /// split from its legs touches the top bar of a chair tucked under it, but the bar does not
  /// carry it.
  float OverlapAreaXy(const Eigen::Vector3f& min, const Eigen::Vector3f& max,
                      const Eigen::AlignedBox3f& extent) const {
    const float grow_m = 0.5f * config_.voxel_m;
    const Eigen::Vector2f low = min.head<2>().cwiseMax(extent.min().head<2>()).array() - grow_m;
    const Eigen::Vector2f high = max.head<2>().cwiseMin(extent.max().head<2>()).array() + grow_m;
    return (high - low).cwiseMax(0.f).prod();
  }

  /// Each object's cells (once per cell, in key order), the points of its footprint (a cell's
  /// mean of the object's lowest segment there) and its height range. After GroupSegments, whose
  /// boxes (extents_) give the height range.
  void CollectCells() {
    assert(extents_.size() == out_.objects.size());
    object_cells_.assign(out_.objects.size(), {});
    footprint_points_.assign(out_.objects.size(), {});
    std::vector<size_t> last_run(out_.objects.size(), SIZE_MAX);  // the run an object last met
    const auto runs = grid_.runs();
    for (size_t r = 0; r < runs.size(); ++r) {
      for (const CellEntry& entry : grid_.items(runs[r])) {  // in segment order
        const int o = out_.segment_object[entry.segment];
        if (last_run[o] == r) continue;
        last_run[o] = r;
        object_cells_[o].push_back(static_cast<uint32_t>(r));
        // Cells at floor level are as often floor the grouping took in as the object's feet.
        if (entry.mean.z() >= config_.ignore_below_z_m) {
          footprint_points_[o].push_back(entry.mean.head<2>());
        }
      }
    }
    for (size_t o = 0; o < out_.objects.size(); ++o) {
      ObjectHypothesis& object = out_.objects[o];
      object.num_cells = static_cast<int>(object_cells_[o].size());
      object.z_min_m = extents_[o].min().z(), object.z_max_m = extents_[o].max().z();
    }
  }

  void MeasureFootprint(int o) {
    const Footprint footprint =
        MinimalRectangle(footprint_points_[o], config_.footprint_trim_fraction);
    out_.objects[o].footprint_long_m = footprint.long_m;
    out_.objects[o].footprint_short_m = footprint.short_m;
  }

  /// True when segment s belongs to an object that may block object o: not the floor, not o,
  /// its supporters or its load, and a wall only when walls_block (nothing rests on a box from
  /// a wall beside it).
  bool MayBlock(int o, uint32_t s, bool walls_block) const {
    const SegmentRole role = out_.roles[s];
    if (role == SegmentRole::kFloor || (!walls_block && role == SegmentRole::kWall)) return false;
    const int other = out_.segment_object[s];
    return other != o && !supporters_[o].count(other) && !load_[o].count(other);
  }

  /// True when the cell's centre lies in the floor band where nothing counts as a blocker.
  bool InIgnoredBand(const Eigen::Vector3i& cell) const {
    return (cell.z() + 0.5f) * config_.voxel_m < config_.ignore_below_z_m;
  }

  /// Calls visit(entries) for each occupied cell of the column of `from` from its layer up to
  /// layer z_high, bottom up, skipping the ignored floor band when skip_floor_band.
  template <typename Visit>
  void ForEachCellInColumn(const Eigen::Vector3i& from, int z_high, bool skip_floor_band,
                           Visit&& visit) const {
    const auto runs = grid_.runs();
    for (uint32_t r : grid_.ColumnFrom(from)) {
      const Eigen::Vector3i occupied = VoxelOfKey(runs[r].key);
      if (occupied.z() > z_high) break;
      if (skip_floor_band && InIgnoredBand(occupied)) continue;
      visit(grid_.items(runs[r]));
    }
  }

  /// How many occupied cells of the column of `from`, from its layer up to layer z_high, hold
  /// an entry `counts` accepts (the ignored floor band skipped when skip_floor_band).
  template <typename Counts>
  int CountCellsInColumn(const Eigen::Vector3i& from, int z_high, bool skip_floor_band,
                         Counts&& counts) const {
    int count = 0;
    ForEachCellInColumn(from, z_high, skip_floor_band, [&](std::span<const CellEntry> entries) {
      count += std::any_of(entries.begin(), entries.end(), counts);
    });
    return count;
  }

  /// How many cells of the column of `cell`, from cell.z() + first_dz to cell.z() + last_dz and
  /// above the ignored floor band, hold a segment that may block object o (walls too). One
  /// lookup of the column, not one per cell: the sweeps over a table top's air are most lookups.
  int BlockingCellsAbove(int o, const Eigen::Vector3i& cell, int first_dz, int last_dz) const {
    return CountCellsInColumn(cell + Eigen::Vector3i(0, 0, first_dz), cell.z() + last_dz, true,
                              [&](const CellEntry& e) { return MayBlock(o, e.segment, true); });
  }

  /// The highest point (metres) of object o's entries among a cell's entries.
  float OwnTopInCell(int o, std::span<const CellEntry> entries) const {
    float top_m = -INFINITY;
    for (const CellEntry& e : entries) {
      if (out_.segment_object[e.segment] == o) top_m = std::max(top_m, e.mean.z());
    }
    return top_m;
  }

  /// How many cells of the column of `cell`, in the layers a slab of slab_thickness_m reaches
  /// down from, hold a horizontal surface of a segment that may block object o whose point lies
  /// at most slab_thickness_m over own_top_m: a table top seen from above is a slab, and the
  /// chair back just under its visible surface meets its edge.
  int SlabCellsAbove(int o, const Eigen::Vector3i& cell, float own_top_m) const {
    const int z_high = cell.z() + slab_layers_;
    if (!surface_layers_.MayHold(cell.x(), cell.y(), cell.z() + 1, z_high, o)) return 0;
    return CountCellsInColumn(
        cell + Eigen::Vector3i(0, 0, 1), z_high, false, [&](const CellEntry& e) {
          const float rise_m = e.mean.z() - own_top_m;
          return rise_m > 0.f && rise_m <= config_.slab_thickness_m &&
                 stats_[e.segment].horizontal() && MayBlock(o, e.segment, false);
        });
  }

  /// True when the cell `above` (its entries above_entries) holds another object (not a
  /// supporter, its load or a wall) whose points lie over object o's points among cell_entries,
  /// within half a voxel horizontally. The voxel grid alone would put a table edge 1 cm beside a
  /// chair's back over the chair. An upright blocker segment that reaches down to the object's
  /// point stands beside it, not over it (a table leg 2 cm from the seat of a tucked chair): two
  /// solid things cannot share a column with one both under and over the other. The segment's
  /// lowest point is taken wherever the view shows it, because the seat hides the leg's lower
  /// part in the seat's own columns.
  bool BlocksOverhead(int o, std::span<const CellEntry> cell_entries, const Eigen::Vector3i& above,
                      std::span<const CellEntry> above_entries) const {
    if (InIgnoredBand(above)) return false;
    const float radius_m = 0.5f * config_.voxel_m;
    for (const CellEntry& blocker : above_entries) {
      if (!MayBlock(o, blocker.segment, false)) continue;
      const SegmentStats& blocker_stats = stats_[blocker.segment];
      // Only an upright part (a leg, a post, a vertical board) can stand beside: a segment that
      // is mostly a horizontal surface is a roof, even when a leg of it reaches the floor.
      const bool upright = std::abs(blocker_stats.pca_normal.z()) < kUprightMaxNormalZ;
      const float bottom_m = upright ? blocker_stats.min.z() : INFINITY;
      for (const CellEntry& own : cell_entries) {
        if (out_.segment_object[own.segment] != o || bottom_m <= own.mean.z()) continue;
        if ((blocker.mean.head<2>() - own.mean.head<2>()).norm() <= radius_m) return true;
      }
    }
    return false;
  }

  /// Each movable segment's outline from above: the convex hull of its cells' means.
  void CollectOutlines() {
    std::vector<std::vector<Eigen::Vector2f>> means(stats_.size());
    for (const auto& run : grid_.runs()) {
      for (const CellEntry& entry : grid_.items(run)) {
        if (Movable(entry.segment)) means[entry.segment].push_back(entry.mean.head<2>());
      }
    }
    outlines_.resize(stats_.size());
    for (size_t s = 0; s < stats_.size(); ++s) outlines_[s] = ConvexOutline(std::move(means[s]));
  }

  /// The free travels (metres) along u of object o's segments among a cell's entries: any_m to
  /// the nearest point among a moved cell's entries of an object that may block it (as in
  /// MayBlock), foreign_m to the nearest such point of a segment that is no likely piece of o
  /// (LikelyPieceOf); INFINITY where nothing there blocks. Each segment moves as its outline from
  /// above, so that a point beside its path (a chair back along a table's slanted edge) or over its
  /// own footprint is not met, and a chair 0.09 m from a table and one 0.12 m away come out on the
  /// right sides of a 0.10 m clearance.
  Gaps GapsAlong(int o, std::span<const CellEntry> cell_entries,
                 std::span<const CellEntry> moved_entries, const Eigen::Vector2f& u) const {
    Gaps gaps;
    const float margin_m = 0.5f * config_.voxel_m;
    for (const CellEntry& blocker : moved_entries) {
      if (!MayBlock(o, blocker.segment, true)) continue;
      const bool foreign = !LikelyPieceOf(blocker.segment, o);
      for (const CellEntry& own : cell_entries) {
        if (out_.segment_object[own.segment] != o) continue;
        const float gap_m =
            TravelToPoint(outlines_[own.segment], blocker.mean.head<2>(), u, margin_m);
        gaps.any_m = std::min(gaps.any_m, gap_m);
        if (foreign) gaps.foreign_m = std::min(gaps.foreign_m, gap_m);
      }
    }
    return gaps;
  }

  void MeasurePushes(int o, ObjectHypothesis& object) {
    const int steps =
        std::max(1, static_cast<int>(std::lround(limits_.block_clearance_m / config_.voxel_m)));
    const int above_steps = static_cast<int>(std::lround(config_.above_search_m / config_.voxel_m));
    const int top_cell = static_cast<int>(std::floor(object.z_max_m / config_.voxel_m));
    const auto runs = grid_.runs();
    std::vector<float> own_top_m;  // per cell of the object, its highest point there (metres)
    own_top_m.reserve(object_cells_[o].size());
    for (uint32_t r : object_cells_[o]) own_top_m.push_back(OwnTopInCell(o, grid_.items(runs[r])));
    for (int d = 0; d < 4; ++d) {
      const Eigen::Vector2f u(kDirections[d][0], kDirections[d][1]);
      float first_hit_m = limits_.block_clearance_m + config_.voxel_m;
      int hits = 0, foreign_hits = 0, hits_above = 0, slab_hits = 0;
      const int axis = kDirections[d][0] != 0 ? 0 : 1;
      const int sign = kDirections[d][axis];
      for (size_t c = 0; c < object_cells_[o].size(); ++c) {
        const uint32_t r = object_cells_[o][c];
        const Eigen::Vector3i cell = VoxelOfKey(runs[r].key);
        if (InIgnoredBand(cell)) continue;  // and so is every cell of its row
        // The occupied cells 1 .. steps + 1 along u: the cells between hold nothing to meet.
        grid_.ForEachAlongRow(r, axis, sign, steps + 1, [&](uint32_t moved) {
          const Gaps gaps = GapsAlong(o, grid_.items(runs[r]), grid_.items(runs[moved]), u);
          if (gaps.any_m <= limits_.block_clearance_m) {
            ++hits;
            first_hit_m = std::min(first_hit_m, std::max(gaps.any_m, 0.f));
          }
          foreign_hits += gaps.foreign_m <= limits_.block_clearance_m;
        });
        for (int k = 1; k <= steps; ++k) {
          const Eigen::Vector3i moved =
              cell + Eigen::Vector3i(k * kDirections[d][0], k * kDirections[d][1], 0);
          slab_hits += SlabCellsAbove(o, moved, own_top_m[c]);
        }
        if (cell.z() < top_cell - 1) continue;
        for (int k = 1; k <= steps; ++k) {
          const Eigen::Vector3i moved =
              cell + Eigen::Vector3i(k * kDirections[d][0], k * kDirections[d][1], 0);
          hits_above += BlockingCellsAbove(o, moved, 1, above_steps);
        }
      }
      object.push_hits[d] = hits;
      object.foreign_push_hits[d] = foreign_hits;
      object.push_hits_above[d] = hits_above;
      object.slab_hits[d] = slab_hits;
      object.push_free_m[d] = first_hit_m;
    }
  }

  /// Calls visit(entry) for each entry of the occupied cells of column (x, y) whose layers lie
  /// in [z_low, z_high] above the ignored floor band.
  template <typename Visit>
  void ForEachEntryInColumn(int x, int y, int z_low, int z_high, Visit&& visit) const {
    ForEachCellInColumn(Eigen::Vector3i(x, y, z_low), z_high, true,
                        [&](std::span<const CellEntry> entries) {
                          for (const CellEntry& entry : entries) visit(entry);
                        });
  }

  /// The index of the grid cell holding a coordinate (metres).
  int CellOf(float m) const { return static_cast<int>(std::floor(m / config_.voxel_m)); }

  /// Calls visit(x, y) for each column of cells that may hold a point the outline meets within
  /// the clearance when pushed in direction d (TravelToPoint's margins included): one row of
  /// columns across the push at a time, from its leading edge there to the clearance ahead.
  template <typename Visit>
  void ForEachColumnAhead(const std::vector<Eigen::Vector2f>& outline, int d, Visit&& visit) const {
    const Eigen::Vector2f u(kDirections[d][0], kDirections[d][1]);
    const int axis = u.x() != 0 ? 0 : 1, across = 1 - axis;
    const float sign = u[axis], lateral_sign = Eigen::Vector2f(-u.y(), u.x())[across];
    const float voxel_m = config_.voxel_m, margin_m = 0.5f * voxel_m;
    float low_m = INFINITY, high_m = -INFINITY;
    for (const Eigen::Vector2f& p : outline) {
      low_m = std::min(low_m, p[across]), high_m = std::max(high_m, p[across]);
    }
    for (int i = CellOf(low_m - margin_m); i <= CellOf(high_m + margin_m); ++i) {
      const float w_a = lateral_sign * i * voxel_m, w_b = lateral_sign * (i + 1) * voxel_m;
      float nearest_m = 0, furthest_m = 0;
      if (!LeadingEdgeRange(outline, u, std::min(w_a, w_b), std::max(w_a, w_b), margin_m, nearest_m,
                            furthest_m)) {
        continue;
      }
      const float from_m = sign * (nearest_m - margin_m);
      const float to_m = sign * (furthest_m + limits_.block_clearance_m);
      for (int k = CellOf(std::min(from_m, to_m)); k <= CellOf(std::max(from_m, to_m)); ++k) {
        visit(axis == 0 ? k : i, axis == 0 ? i : k);
      }
    }
  }

  /// The pushes of object o taken as a solid prism: its whole outline from above (the convex
  /// hull of its footprint points) from PrismBottom up to its top. A box's hidden back face, or
  /// its top over a lower neighbour, then meets what the rows of its visible cells never reach.
  /// A cell entry of an object that may block it (as in MayBlock, walls too) in the prism's
  /// layers blocks when TravelToPoint of the object's outline meets it within the clearance.
  void MeasurePrismPushes(int o, ObjectHypothesis& object) const {
    object.prism_hits.fill(0);
    object.prism_free_m.fill(limits_.block_clearance_m + config_.voxel_m);
    const std::vector<Eigen::Vector2f> outline = ConvexOutline(footprint_points_[o]);
    if (outline.empty()) return;
    const float margin_m = 0.5f * config_.voxel_m;
    const int z_low = CellOf(PrismBottom(o)), z_high = CellOf(object.z_max_m);
    for (int d = 0; d < 4; ++d) {
      const Eigen::Vector2f u(kDirections[d][0], kDirections[d][1]);
      const auto test = [&](const CellEntry& entry) {
        if (!MayBlock(o, entry.segment, true)) return;
        const float gap_m = TravelToPoint(outline, entry.mean.head<2>(), u, margin_m);
        if (gap_m > limits_.block_clearance_m) return;
        ++object.prism_hits[d];
        object.prism_free_m[d] = std::min(object.prism_free_m[d], std::max(gap_m, 0.f));
      };
      SweptCells cells;
      ForEachColumnAhead(outline, d, [&](int x, int y) {
        ForEachEntryInColumn(x, y, z_low, z_high, test);
        CountUnseenInColumn(outline, u, x, y, z_low, z_high, cells);
      });
      object.prism_unseen[d] = cells.UnseenShare();
    }
  }

  /// The cells a prism's push sweeps into, and how many of them the sensor never saw.
  struct SweptCells {
    int swept = 0;   ///< cells swept into within the clearance
    int unseen = 0;  ///< of those, behind the nearest return or with none near their ray
    /// The unseen share; 0 when the push sweeps into no cell.
    float UnseenShare() const {
      return swept == 0 ? 0.f : static_cast<float>(unseen) / static_cast<float>(swept);
    }
  };

  /// Counts into cells the layers z_low .. z_high (above the ignored floor band) of column
  /// (x, y) when the outline, pushed along u, meets the column's centre within the clearance,
  /// and among them those that lie behind the nearest return or have none near their ray.
  void CountUnseenInColumn(const std::vector<Eigen::Vector2f>& outline, const Eigen::Vector2f& u,
                           int x, int y, int z_low, int z_high, SweptCells& cells) const {
    const float voxel_m = config_.voxel_m;
    const Eigen::Vector2f centre = (Eigen::Vector2f(x, y).array() + 0.5f) * voxel_m;
    const float travel_m = TravelToPoint(outline, centre, u, 0.f);
    if (!(travel_m <= limits_.block_clearance_m)) return;  // beside, behind or beyond
    for (int z = z_low; z <= z_high; ++z) {
      if (InIgnoredBand(Eigen::Vector3i(x, y, z))) continue;
      const Sight sight = visibility_->SightOf(
          Eigen::Vector3f(centre.x(), centre.y(), (z + 0.5f) * voxel_m), voxel_m);
      ++cells.swept;
      cells.unseen += sight == Sight::kHidden || sight == Sight::kNoReturn;
    }
  }

  /// The bottom (metres) of object o taken as a solid prism: the floor when nothing supports it
  /// (everything rests on something, and the view seldom shows an object's foot), else its
  /// lowest point.
  float PrismBottom(int o) const { return supporters_[o].empty() ? 0.f : out_.objects[o].z_min_m; }

  void MeasureLift(int o, ObjectHypothesis& object) {
    const int steps =
        std::max(1, static_cast<int>(std::lround(limits_.lift_clearance_m / config_.voxel_m)));
    int hits = 0;
    const auto runs = grid_.runs();
    for (uint32_t cell_run : object_cells_[o]) {
      const Eigen::Vector3i cell = VoxelOfKey(runs[cell_run].key);
      // The column from the cell up: the cell itself first, then the occupied cells above it.
      std::span<const CellEntry> cell_entries;
      for (uint32_t r : grid_.ColumnFrom(cell)) {
        const Eigen::Vector3i occupied = VoxelOfKey(runs[r].key);
        const int dz = occupied.z() - cell.z();
        if (dz > steps) break;
        if (dz == 0) {
          cell_entries = grid_.items(runs[r]);
        } else {
          hits += BlocksOverhead(o, cell_entries, occupied, grid_.items(runs[r]));
        }
      }
    }
    object.lift_hits = hits + static_cast<int>(load_[o].size());
  }

  void MeasureParts(ObjectHypothesis& object) {
    object.min_part_width_m = 1.f;
    object.thin_parts = 0;
    for (uint32_t s : object.segments) {
      if (stats_[s].max.z() < limits_.reach_min_z_m || stats_[s].num_points < 4) continue;
      const float width = std::min(stats_[s].width_m(), 1.f);
      object.min_part_width_m = std::min(object.min_part_width_m, width);
      object.thin_parts += width <= limits_.grip_max_width_m;
    }
  }

  void ApplyRules(ObjectHypothesis& object) const {
    const bool reach =
        object.z_max_m >= limits_.reach_min_z_m && object.z_min_m <= limits_.reach_max_z_m;
    for (int d = 0; d < 4; ++d) object.rule[d] = reach && object.push_hits[d] == 0;
    const float height =
        object.z_max_m - std::max(0.f, object.z_min_m - limits_.support_tolerance_m);
    object.rule[4] = object.lift_hits == 0 &&
                     object.footprint_long_m <= limits_.lift_max_footprint_m &&
                     height <= limits_.lift_max_height_m;
    object.rule[5] = object.thin_parts > 0;
  }

  void MeasureEvidence(int o) {
    ObjectHypothesis& object = out_.objects[o];
    MeasurePushes(o, object);
    MeasurePrismPushes(o, object);
    MeasureLift(o, object);
    MeasureParts(object);
    ApplyRules(object);
  }

  const std::vector<SegmentStats>& stats_;
  ProfileLimits limits_;
  HypothesisConfig config_;
  std::vector<SegmentVoxel> voxels_;
  OccupancyGrid grid_;
  const affmap_segmented_view& view_;  ///< outlives the builder (BuildHypotheses' argument)
  std::optional<ViewVisibility> visibility_;  ///< what the sensor saw (Build sets it)
  int slab_layers_;  ///< the layers a slab of slab_thickness_m reaches over a cell
  ViewHypotheses out_;
  std::vector<std::set<int>> supporters_, load_;
  std::vector<std::vector<int>> likely_piece_of_;  ///< per segment, see CollectLikelyPieces
  std::vector<Eigen::AlignedBox3f> extents_;  ///< per object, its segments' bounding box
  SurfaceLayers surface_layers_;  ///< where horizontal movable surfaces lie, for the slab search
  std::vector<std::vector<uint32_t>> object_cells_;  ///< run indices of each object's cells
  std::vector<std::vector<Eigen::Vector2f>> footprint_points_;
  std::vector<std::vector<Eigen::Vector2f>> outlines_;  ///< per segment, empty unless movable
};

}  // namespace

ProfileLimits ProfileLimitsFromJson(const char* text) {
  ProfileLimits limits;
  if (text == nullptr) return limits;
  const auto j = nlohmann::json::parse(text);
  limits.block_clearance_m = j.value("block_clearance", limits.block_clearance_m);
  limits.lift_clearance_m = j.value("lift_clearance", limits.lift_clearance_m);
  limits.lift_max_footprint_m = j.value("lift_max_footprint", limits.lift_max_footprint_m);
  limits.lift_max_height_m = j.value("lift_max_height", limits.lift_max_height_m);
  limits.grip_max_width_m = j.value("grip_max_width", limits.grip_max_width_m);
  limits.reach_min_z_m = j.value("reach_min_z", limits.reach_min_z_m);
  limits.reach_max_z_m = j.value("reach_max_z", limits.reach_max_z_m);
  limits.support_tolerance_m = j.value("support_tolerance", limits.support_tolerance_m);
  return limits;
}

namespace {

/// A length of HypothesisConfig that the plugin's JSON config may set, and its allowed range.
struct ConfigLength {
  const char* key;
  float HypothesisConfig::*field;
  float min_m, max_m;
};

constexpr ConfigLength kConfigLengths[] = {
    {"voxel_m", &HypothesisConfig::voxel_m, 0.005f, 0.2f},
    {"floor_max_z_m", &HypothesisConfig::floor_max_z_m, 0.f, 0.5f},
    {"wall_min_top_z_m", &HypothesisConfig::wall_min_top_z_m, 0.5f, 5.f},
    {"wall_min_span_z_m", &HypothesisConfig::wall_min_span_z_m, 0.3f, 5.f},
    {"wall_min_length_m", &HypothesisConfig::wall_min_length_m, 0.3f, 20.f},
    {"surface_under_surface_m", &HypothesisConfig::surface_under_surface_m, 0.02f, 2.f},
    {"above_search_m", &HypothesisConfig::above_search_m, 0.f, 2.f},
};

/// A range bound as it reads in an error message ("0.2", not "0.200000").
std::string FormatNumber(float value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

std::vector<std::string> HypothesisConfigKeys() {
  std::vector<std::string> keys = {"threads"};
  for (const ConfigLength& length : kConfigLengths) keys.push_back(length.key);
  return keys;
}

HypothesisConfig HypothesisConfigFromJson(const nlohmann::json& j) {
  HypothesisConfig config;
  const auto number = [&j](const char* key, auto fallback) {
    const auto it = j.find(key);
    if (it == j.end()) return fallback;
    if (!it->is_number()) throw std::invalid_argument(std::string(key) + " must be a number");
    return it->template get<decltype(fallback)>();
  };
  for (const ConfigLength& length : kConfigLengths) {
    // Read as a double and checked before narrowing: 1e40 is refused, not made infinite.
    const double value = number(length.key, static_cast<double>(config.*length.field));
    if (!(value >= length.min_m && value <= length.max_m)) {
      throw std::invalid_argument(std::string(length.key) + " must be in [" +
                                  FormatNumber(length.min_m) + ", " + FormatNumber(length.max_m) +
                                  "]");
    }
    config.*length.field = static_cast<float>(value);
  }
  config.threads = number("threads", config.threads);
  if (config.threads < 1 || config.threads > 16) {
    throw std::invalid_argument("threads must be in [1, 16]");
  }
  return config;
}

ViewHypotheses BuildHypotheses(const affmap_segmented_view& view,
                               const std::vector<SegmentStats>& stats, const ProfileLimits& limits,
                               const HypothesisConfig& config) {
  return HypothesisBuilder(view, stats, limits, config).Build();
}

GroupingPairRows BuildGroupingPairRows(const affmap_segmented_view& view,
                                       const std::vector<SegmentStats>& stats,
                                       const ProfileLimits& limits, const HypothesisConfig& config,
                                       const std::vector<uint32_t>& segment_object_id) {
  return HypothesisBuilder(view, stats, limits, config).TrainingPairs(segment_object_id);
}

}  // namespace affmap::plugins
