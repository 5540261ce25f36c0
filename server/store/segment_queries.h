// Queries on the segments and labels tables.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "store/sqlite_connection.h"
#include "store/store.h"

namespace affmap::store::internal {

/// "segment 7 not found in map 'lab'".
Status SegmentNotFound(int64_t id, const std::string& map);
/// Ok when segment id belongs to map_id, else kNotFound.
Status CheckSegmentInMap(Connection& connection, int64_t map_id, const std::string& map,
                         int64_t id);
/// Inserts one segment of scan segment.scan_id into map_id; sets segment.id.
Status WriteSegment(Connection& connection, int64_t map_id, SegmentRecord& segment);
/// Inserts or replaces the labels of one segment (at defaults to now).
Status WriteLabels(Connection& connection, int64_t segment_id, const LabelRecord& labels);
/// Every segment of a map with labels, without point indices and features, id ascending.
Result<std::vector<SegmentRecord>> ReadSegments(Connection& connection, int64_t map_id);
/// One segment of a map with everything.
Result<SegmentRecord> ReadSegment(Connection& connection, const std::string& map, int64_t id);
/// Sets the probabilities and entropy of one segment; false when it does not exist.
Result<bool> WriteScore(Connection& connection, const SegmentScore& score);
/// Id, scan, map and features of every segment whose id is above after_id, id ascending.
Result<std::vector<SegmentRecord>> ReadFeaturesAfter(Connection& connection, int64_t after_id);
/// Labelled segments with features, of one map (or every map when map_id is empty).
Result<std::vector<SegmentRecord>> ReadLabelled(Connection& connection,
                                                std::optional<int64_t> map_id);

}  // namespace affmap::store::internal
