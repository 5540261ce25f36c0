// Queries on objects (their members are the segments whose object_id names them) and octrees.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "store/sqlite_connection.h"
#include "store/store.h"

namespace affmap::store::internal {

/// Replaces every object of a map and every segment's object_id; call in a write transaction.
/// kNotFound for a member that is not a segment of the map, kInvalidValue for a segment named
/// by two objects or two objects with one id.
Status WriteObjects(Connection& connection, int64_t map_id, const std::string& map,
                    const std::vector<ObjectRecord>& objects);
/// Removes the objects `removed`, then replaces (or adds) the objects `upserts` with their
/// members; other objects stay. Call in a write transaction; errors as WriteObjects.
Status WriteObjectChanges(Connection& connection, int64_t map_id, const std::string& map,
                          const std::vector<ObjectRecord>& upserts,
                          const std::vector<int64_t>& removed);
/// The objects of a map by id, members ascending.
Result<std::vector<ObjectRecord>> ReadObjects(Connection& connection, int64_t map_id,
                                              const std::string& map);
/// Inserts or replaces the octree of a map.
Status WriteOctree(Connection& connection, int64_t map_id, const std::string& bt_bytes,
                   int64_t last_scan_id);
/// The octree of a map and its last scan id, or kNotFound.
Result<std::pair<std::string, int64_t>> ReadOctree(Connection& connection, int64_t map_id,
                                                   const std::string& map);

}  // namespace affmap::store::internal
