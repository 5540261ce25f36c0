#include "store/object_queries.h"

#include <map>

#include "store/clock.h"
#include "store/segment_queries.h"

namespace affmap::store::internal {
namespace {

Status ClearObjects(Connection& connection, int64_t map_id) {
  Result<Statement> clear_ids = connection.Prepare(
      "UPDATE segments SET object_id = NULL WHERE map_id = ? AND object_id IS NOT NULL");
  if (!clear_ids.ok()) return clear_ids.status();
  clear_ids->Bind(1, map_id);
  Status status = clear_ids->Run();
  if (!status.ok()) return status;
  Result<Statement> remove = connection.Prepare("DELETE FROM objects WHERE map_id = ?");
  if (!remove.ok()) return remove.status();
  remove->Bind(1, map_id);
  return remove->Run();
}

Status InsertObjectRow(Connection& connection, int64_t map_id, const ObjectRecord& object) {
  Result<Statement> stmt = connection.Prepare(
      "INSERT INTO objects (map_id, id, p_pushable_forward, p_pushable_backward, "
      "p_pushable_left, p_pushable_right, p_liftable, p_graspable, entropy, num_points) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, map_id).Bind(2, object.id);
  for (int i = 0; i < kNumLabels; ++i) {
    stmt->Bind(3 + i, static_cast<double>(object.probabilities[i]));
  }
  stmt->Bind(9, object.entropy).Bind(10, object.num_points);
  Status status = stmt->Run();
  if (status.code() == ErrorCode::kInvalidValue) {
    return Status(ErrorCode::kInvalidValue, "object id " + std::to_string(object.id) +
                                                " appears twice in map '" + object.map + "'");
  }
  return status;
}

Status AssignMember(Connection& connection, int64_t map_id, const std::string& map,
                    int64_t object_id, int64_t segment_id) {
  Result<Statement> stmt = connection.Prepare(
      "UPDATE segments SET object_id = ?1 WHERE id = ?2 AND map_id = ?3 "
      "AND (object_id IS NULL OR object_id = ?1)");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, object_id).Bind(2, segment_id).Bind(3, map_id);
  Status status = stmt->Run();
  if (!status.ok() || connection.Changes() > 0) return status;
  Result<Statement> exists =
      connection.Prepare("SELECT object_id FROM segments WHERE id = ? AND map_id = ?");
  if (!exists.ok()) return exists.status();
  exists->Bind(1, segment_id).Bind(2, map_id);
  Result<bool> row = exists->Next();
  if (!row.ok()) return row.status();
  if (!row.value()) return SegmentNotFound(segment_id, map);
  return Status(ErrorCode::kInvalidValue,
                "segment " + std::to_string(segment_id) + " is a member of objects " +
                    std::to_string(exists->Int(0)) + " and " + std::to_string(object_id));
}

ObjectRecord ObjectFromRow(const Statement& row, const std::string& map) {
  ObjectRecord object;
  object.id = row.Int(0);
  object.map = map;
  for (int i = 0; i < kNumLabels; ++i)
    object.probabilities[i] = static_cast<float>(row.Real(1 + i));
  object.entropy = row.Real(7);
  object.num_points = row.Int(8);
  return object;
}

// Appends each member segment (object_id, id ascending) to its object.
Status ReadMembers(Connection& connection, int64_t map_id, std::vector<ObjectRecord>& objects) {
  std::map<int64_t, ObjectRecord*> by_id;
  for (ObjectRecord& object : objects) by_id[object.id] = &object;
  Result<Statement> stmt = connection.Prepare(
      "SELECT object_id, id FROM segments WHERE map_id = ? AND object_id IS NOT NULL "
      "ORDER BY object_id, id");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, map_id);
  while (true) {
    Result<bool> row = stmt->Next();
    if (!row.ok()) return row.status();
    if (!row.value()) return Status::Ok();
    auto found = by_id.find(stmt->Int(0));
    if (found != by_id.end()) found->second->member_segments.push_back(stmt->Int(1));
  }
}

/// Drops one object and clears its members' object_id.
Status RemoveObject(Connection& connection, int64_t map_id, int64_t object_id) {
  Result<Statement> clear_ids =
      connection.Prepare("UPDATE segments SET object_id = NULL WHERE map_id = ? AND object_id = ?");
  if (!clear_ids.ok()) return clear_ids.status();
  clear_ids->Bind(1, map_id).Bind(2, object_id);
  if (Status status = clear_ids->Run(); !status.ok()) return status;
  Result<Statement> remove = connection.Prepare("DELETE FROM objects WHERE map_id = ? AND id = ?");
  if (!remove.ok()) return remove.status();
  remove->Bind(1, map_id).Bind(2, object_id);
  return remove->Run();
}

/// Inserts an object row and points its members at it.
Status InsertObject(Connection& connection, int64_t map_id, const std::string& map,
                    const ObjectRecord& object) {
  ObjectRecord named = object;
  named.map = map;
  Status status = InsertObjectRow(connection, map_id, named);
  for (size_t i = 0; status.ok() && i < object.member_segments.size(); ++i) {
    status = AssignMember(connection, map_id, map, object.id, object.member_segments[i]);
  }
  return status;
}

}  // namespace

Status WriteObjectChanges(Connection& connection, int64_t map_id, const std::string& map,
                          const std::vector<ObjectRecord>& upserts,
                          const std::vector<int64_t>& removed) {
  for (int64_t id : removed) {
    if (Status status = RemoveObject(connection, map_id, id); !status.ok()) return status;
  }
  for (const ObjectRecord& object : upserts) {
    if (Status status = RemoveObject(connection, map_id, object.id); !status.ok()) return status;
  }
  for (const ObjectRecord& object : upserts) {
    if (Status status = InsertObject(connection, map_id, map, object); !status.ok()) return status;
  }
  return Status::Ok();
}

Status WriteObjects(Connection& connection, int64_t map_id, const std::string& map,
                    const std::vector<ObjectRecord>& objects) {
  Status status = ClearObjects(connection, map_id);
  for (size_t i = 0; status.ok() && i < objects.size(); ++i) {
    status = InsertObject(connection, map_id, map, objects[i]);
  }
  return status;
}

Result<std::vector<ObjectRecord>> ReadObjects(Connection& connection, int64_t map_id,
                                              const std::string& map) {
  Result<Statement> stmt = connection.Prepare(
      "SELECT id, p_pushable_forward, p_pushable_backward, p_pushable_left, p_pushable_right, "
      "p_liftable, p_graspable, entropy, num_points FROM objects WHERE map_id = ? ORDER BY id");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, map_id);
  std::vector<ObjectRecord> objects;
  while (true) {
    Result<bool> row = stmt->Next();
    if (!row.ok()) return row.status();
    if (!row.value()) break;
    objects.push_back(ObjectFromRow(*stmt, map));
  }
  Status status = ReadMembers(connection, map_id, objects);
  if (!status.ok()) return status;
  return objects;
}

Status WriteOctree(Connection& connection, int64_t map_id, const std::string& bt_bytes,
                   int64_t last_scan_id) {
  Result<Statement> stmt = connection.Prepare(
      "INSERT INTO octrees (map_id, last_scan_id, saved_at, bt) VALUES (?, ?, ?, ?) "
      "ON CONFLICT (map_id) DO UPDATE SET last_scan_id = excluded.last_scan_id, "
      "saved_at = excluded.saved_at, bt = excluded.bt");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, map_id).Bind(2, last_scan_id).BindText(3, NowRfc3339());
  stmt->BindBlobUncopied(4, bt_bytes);  // bt_bytes outlives Run
  return stmt->Run();
}

Result<std::pair<std::string, int64_t>> ReadOctree(Connection& connection, int64_t map_id,
                                                   const std::string& map) {
  Result<Statement> stmt =
      connection.Prepare("SELECT bt, last_scan_id FROM octrees WHERE map_id = ?");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, map_id);
  Result<bool> row = stmt->Next();
  if (!row.ok()) return row.status();
  if (!row.value()) {
    return Status(ErrorCode::kNotFound, "no octree saved for map '" + map + "'");
  }
  return std::make_pair(stmt->Blob(0), stmt->Int(1));
}

}  // namespace affmap::store::internal
