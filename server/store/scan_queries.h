// Queries on the scans table (a scan's segments are written with it).
#pragma once

#include <string>
#include <vector>

#include "store/sqlite_connection.h"
#include "store/store.h"

namespace affmap::store::internal {

/// Inserts the scan (creating its map with defaults) and its segments; call inside a write
/// transaction. Sets the ids.
Status WriteScan(Connection& connection, ScanRecord& scan, std::vector<SegmentRecord>& segments);
/// One scan of a map, or kNotFound ("scan 12 not found in map 'lab'").
Result<ScanRecord> ReadScan(Connection& connection, const std::string& map, int64_t id,
                            ScanParts parts);
/// A page of scans of a map (limit < 0: all), id ascending; *total (when given) the count.
Result<std::vector<ScanRecord>> ReadScans(Connection& connection, const std::string& map, int limit,
                                          int offset, int64_t* total);
/// Every scan id of a map, ascending.
Result<std::vector<int64_t>> ReadScanIds(Connection& connection, const std::string& map);
/// Records model_id as the model whose scores the scan's segments carry; a scan deleted meanwhile
/// is skipped.
Status WriteScanModel(Connection& connection, int64_t scan_id, int64_t model_id);
/// Deletes one scan of a map; its segments and labels go with it (foreign keys cascade).
Status RemoveScan(Connection& connection, const std::string& map, int64_t id);

}  // namespace affmap::store::internal
