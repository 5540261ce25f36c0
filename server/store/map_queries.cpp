#include "store/map_queries.h"

#include "store/clock.h"

namespace affmap::store::internal {
namespace {

constexpr const char* kSelectMap =
    "SELECT name, resolution_m, max_range_m, created_at FROM maps WHERE name = ?";

MapRecord MapFromRow(const Statement& row) {
  MapRecord map;
  map.name = row.Text(0);
  map.resolution_m = row.Real(1);
  map.max_range_m = row.Real(2);
  map.created_at = row.Text(3);
  return map;
}

}  // namespace

Status MapNotFound(const std::string& name) {
  return Status(ErrorCode::kNotFound, "map '" + name + "' not found");
}

Result<int64_t> FindMapId(Connection& connection, const std::string& name) {
  Result<Statement> stmt = connection.Prepare("SELECT id FROM maps WHERE name = ?");
  if (!stmt.ok()) return stmt.status();
  stmt->BindText(1, name);
  Result<bool> row = stmt->Next();
  if (!row.ok()) return row.status();
  if (!row.value()) return MapNotFound(name);
  return stmt->Int(0);
}

Result<int64_t> EnsureMapId(Connection& connection, const MapRecord& map) {
  if (map.name.empty()) return Status(ErrorCode::kInvalidArgument, "map name is empty");
  if (!(map.resolution_m > 0) || !(map.max_range_m > 0)) {
    return Status(ErrorCode::kInvalidValue,
                  "map '" + map.name + "': resolution and range must be positive");
  }
  Result<Statement> insert = connection.Prepare(
      "INSERT INTO maps (name, resolution_m, max_range_m, created_at) VALUES (?, ?, ?, ?) "
      "ON CONFLICT (name) DO NOTHING");
  if (!insert.ok()) return insert.status();
  insert->BindText(1, map.name).Bind(2, map.resolution_m).Bind(3, map.max_range_m);
  insert->BindText(4, map.created_at.empty() ? NowRfc3339() : map.created_at);
  Status status = insert->Run();
  if (!status.ok()) return status;
  return FindMapId(connection, map.name);
}

Result<MapRecord> ReadMap(Connection& connection, const std::string& name) {
  Result<Statement> stmt = connection.Prepare(kSelectMap);
  if (!stmt.ok()) return stmt.status();
  stmt->BindText(1, name);
  Result<bool> row = stmt->Next();
  if (!row.ok()) return row.status();
  if (!row.value()) return MapNotFound(name);
  return MapFromRow(*stmt);
}

Result<std::vector<MapRecord>> ReadMaps(Connection& connection) {
  Result<Statement> stmt = connection.Prepare(
      "SELECT name, resolution_m, max_range_m, created_at FROM maps ORDER BY name");
  if (!stmt.ok()) return stmt.status();
  std::vector<MapRecord> maps;
  while (true) {
    Result<bool> row = stmt->Next();
    if (!row.ok()) return row.status();
    if (!row.value()) return maps;
    maps.push_back(MapFromRow(*stmt));
  }
}

}  // namespace affmap::store::internal
