// Object hypotheses of one view: segments grouped into the objects they most likely belong to,
// and the geometric evidence the labelling rules ask about (what blocks a push or a lift, how big
// the whole thing is, whether it has a thin part). Base frame, metres.
#pragma once

#include <Eigen/Core>
#include <array>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "segment_geometry.h"

namespace affmap::plugins {

class GroupingModel;

/// What a segment is taken to be before grouping.
enum class SegmentRole { kFloor, kWall, kMovable };

/// The robot profile constants the evidence is measured against (the spec's names, metres).
struct ProfileLimits {
  float block_clearance_m = 0.10f;
  float lift_clearance_m = 0.10f;
  float lift_max_footprint_m = 0.60f;
  float lift_max_height_m = 0.80f;
  float grip_max_width_m = 0.08f;
  float reach_min_z_m = 0.10f;
  float reach_max_z_m = 1.60f;
  float support_tolerance_m = 0.02f;
};

/// The limits of a robot profile's JSON (the spec's key names); the defaults for null or
/// missing keys. Throws on text that is not JSON.
ProfileLimits ProfileLimitsFromJson(const char* text);

/// Tuning of the grouping; lengths in metres.
struct HypothesisConfig {
  float voxel_m = 0.02f;           ///< occupancy grid resolution
  /// Horizontal segments below this are floor, and an object reaching below it is on the floor.
  float floor_max_z_m = 0.05f;
  /// Segments whose centroid lies this low are floor whatever their normal: a noisy floor patch,
  /// or floor the region growing ran into an object's foot from.
  float floor_max_centroid_z_m = 0.02f;
  float ignore_below_z_m = 0.04f;  ///< cells this low are floor noise for sweeps
  float wall_min_top_z_m = 1.5f;   ///< vertical planes reaching this high are walls
  float wall_min_span_z_m = 1.2f;  ///< ... or spanning this much height
  /// ... or this long along the floor, measured on the middle 94 % of its points (a head-height
  /// sensor sees a wall only to about its own height, often less; a desk's front panel this long
  /// would be taken for a wall too).
  float wall_min_length_m = 1.6f;
  float wall_plane_tolerance_m = 0.03f;  ///< a vertical plane this near a wall's plane is wall
  float wall_piece_margin_m = 0.3f;      ///< ... when within the wall's extent grown by this
  float stack_tolerance_m =
      0.03f;  ///< "entirely above": lowest point over the other's top minus this
  float surface_step_m = 0.015f;  ///< horizontal surfaces further apart in height are stacked
  /// A horizontal surface more than this under another one's outline is never grouped with it.
  float surface_under_surface_m = 0.15f;
  float footprint_trim_fraction = 0.03f;  ///< share of cells cut at each end of a footprint axis
  float above_search_m = 0.30f;           ///< how far above the top a push sweep also looks
  /// An object rests on what it touches only when the segments under it cover this share of its
  /// extent from above, all contacts together.
  float min_carried_share = 0.2f;
  float slab_thickness_m = 0.04f;  ///< a horizontal surface is a slab this thick below its points
  int threads = 2;                        ///< threads measuring the objects' evidence
  /// The learned grouping's model (average linkage on its pair probabilities over the rules'
  /// grouping); nullptr groups by the rules alone.
  const GroupingModel* grouping_model = nullptr;
  /// A blocker the pair model joins to a segment of the pushed object with at least this
  /// probability (while the linkage kept them apart) is a likely piece of it, left out of
  /// foreign_push_hits.
  float likely_piece_min_probability = 0.5f;
  float pair_max_gap_m = 0.25f;  ///< training pairs: bounding boxes at most this far apart (the
                                 ///< model file records it and prediction uses that)
};

/// One object hypothesis and its evidence.
struct ObjectHypothesis {
  std::vector<uint32_t> segments;
  bool is_static = false;  ///< floor or wall
  float z_min_m = 0, z_max_m = 0;
  float footprint_long_m = 0, footprint_short_m = 0;  ///< minimal-area rectangle sides
  int num_cells = 0;
  int num_supporters = 0, num_load = 0;
  int lift_hits = 0;                   ///< other cells met moving up by lift_clearance
  std::array<int, 4> push_hits{};      ///< front, left, back, right (base frame)
  /// push_hits without the blockers the pair model takes for likely pieces of this object
  /// (HypothesisConfig::likely_piece_min_probability); push_hits under the rules' grouping.
  std::array<int, 4> foreign_push_hits{};
  std::array<float, 4> push_free_m{};  ///< free travel to the nearest blocker, or clearance + voxel
  std::array<int, 4> push_hits_above{};  ///< the same sweep extended upwards (occlusion)
  std::array<int, 4> slab_hits{};        ///< cells of blockers' horizontal surfaces at most
                                         ///< slab_thickness_m over the moved cells' points
  std::array<int, 4> prism_hits{};  ///< front, left, back, right: blocker segments' cell entries
                                    ///< met by the object as a solid prism
  std::array<float, 4> prism_free_m{};   ///< that prism's free travel, or clearance + voxel
  /// Share of the cells that prism sweeps into (above the floor band) that lie behind the
  /// nearest return along their ray, or have no return near it (Sight::kHidden, kNoReturn). A
  /// blocker may stand there unseen.
  std::array<float, 4> prism_unseen{};
  float min_part_width_m = 1.f;          ///< thinnest reachable segment
  int thin_parts = 0;                    ///< reachable segments at most grip_max_width wide
  std::array<bool, 6> rule{};            ///< the spec's rules applied to this evidence
};

/// The grouping of a view: each segment's object and role.
struct ViewHypotheses {
  std::vector<SegmentRole> roles;
  std::vector<int> segment_object;
  std::vector<ObjectHypothesis> objects;
};

/// The grouping's tuning from the context plugin's config JSON: threads in [1, 16] and the
/// lengths voxel_m, floor_max_z_m, wall_min_top_z_m, wall_min_span_z_m, wall_min_length_m,
/// surface_under_surface_m and above_search_m, each in its own range; other keys are left to the
/// caller. Throws std::invalid_argument naming the key (and its range, for a number outside it)
/// on a bad value.
HypothesisConfig HypothesisConfigFromJson(const nlohmann::json& config);
/// The keys HypothesisConfigFromJson reads.
std::vector<std::string> HypothesisConfigKeys();

/// Training rows of the learned grouping from one labelled view.
struct GroupingPairRows {
  Eigen::MatrixXf features;          ///< one row per pair, PairFeatureNames() columns
  std::vector<uint8_t> same_object;  ///< 1 when both segments' majority object is one object
};

/// Groups the segments of a view into objects and measures their evidence.
ViewHypotheses BuildHypotheses(const affmap_segmented_view& view,
                               const std::vector<SegmentStats>& stats, const ProfileLimits& limits,
                               const HypothesisConfig& config);

/// The learned grouping's rows for every nearby movable pair of a labelled view whose two
/// segments both have an object (segment_object_id: each segment's majority object, 0 for none).
GroupingPairRows BuildGroupingPairRows(const affmap_segmented_view& view,
                                       const std::vector<SegmentStats>& stats,
                                       const ProfileLimits& limits, const HypothesisConfig& config,
                                       const std::vector<uint32_t>& segment_object_id);

}  // namespace affmap::plugins
