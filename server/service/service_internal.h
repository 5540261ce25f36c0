// Pieces the service's source files share; not part of its interface.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/pose.h"
#include "service/affmap_service.h"

namespace affmap::internal {

/// Feature rows with their truth and cross-validation groups, from any source, for a training
/// job; sources names each source for the model file.
struct TrainingRows {
  std::vector<std::vector<float>> features;
  std::vector<LabelTruth> truth;
  std::vector<int> group;  ///< per row: a scan's or a scene's group, negative: train only
  std::vector<std::string> sources;
};

/// A map's live state from its stored rows: read model and objects; the octree from its
/// snapshot (scans after octree_last_scan_id still to replay); no merger yet.
Result<std::shared_ptr<MapState>> LoadMapState(const store::Store& store,
                                               const store::MapRecord& record,
                                               const ServiceConfig& config);

/// The map with its counts.
MapInfo DescribeMap(const store::Store& store, const MapState& state);

/// A pose from its stored JSON text (identity when empty).
Result<Pose> PoseFromText(const std::string& text);

/// Heading (rotation about z) of a pose, radians.
double YawOf(const Pose& pose);

/// An object's summary from its members' summaries (sorted by id): its probabilities are their
/// point-weighted mean (as in the merge), so they follow a re-scoring of the members.
ObjectSummary SummariseObject(const store::ObjectRecord& object,
                              const std::vector<SegmentSummary>& segments_by_id, EntropyForm form);

/// The octree settings of a map.
OccupancyMapConfig OctreeConfigOf(const store::MapRecord& record, const ServiceConfig& config);

/// A scan's geometry in the map frame: its cloud decoded and transformed.
struct ScanGeometry {
  std::vector<Eigen::Vector3f> points_map;  ///< every point (NaN where none), upload order
  std::vector<int32_t> point_segment;       ///< index in scan per point, -1 none
  std::vector<uint32_t> rgb;                ///< 0x00RRGGBB per point (empty when no colour)
  Eigen::Vector3f sensor_origin_map = Eigen::Vector3f::Zero();
};

/// Decodes a stored scan (cloud and point_segment filled) into map-frame geometry.
Result<ScanGeometry> GeometryOf(const store::ScanRecord& scan, const DecodeLimits& limits);

}  // namespace affmap::internal
