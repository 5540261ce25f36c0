// Queries on the maps table.
#pragma once

#include <string>
#include <vector>

#include "store/sqlite_connection.h"
#include "store/store.h"

namespace affmap::store::internal {

/// "map 'name' not found".
Status MapNotFound(const std::string& name);
/// The row id of a map, or kNotFound.
Result<int64_t> FindMapId(Connection& connection, const std::string& name);
/// The row id of a map, creating it from `map` when absent (created_at defaults to now).
Result<int64_t> EnsureMapId(Connection& connection, const MapRecord& map);
/// One map, or kNotFound.
Result<MapRecord> ReadMap(Connection& connection, const std::string& name);
/// Every map, by name.
Result<std::vector<MapRecord>> ReadMaps(Connection& connection);

}  // namespace affmap::store::internal
