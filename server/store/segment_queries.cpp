#include "store/segment_queries.h"

#include "store/blob_codec.h"
#include "store/clock.h"

namespace affmap::store::internal {
namespace {

// Columns 0..30 that SegmentFromRow reads; callers may append point_indices and features.
constexpr const char* kSegmentColumns =
    "s.id, s.scan_id, m.name, s.index_in_scan, s.p_pushable_forward, s.p_pushable_backward, "
    "s.p_pushable_left, s.p_pushable_right, s.p_liftable, s.p_graspable, s.entropy, "
    "s.centroid_x, s.centroid_y, s.centroid_z, s.bbox_min_x, s.bbox_min_y, s.bbox_min_z, "
    "s.bbox_max_x, s.bbox_max_y, s.bbox_max_z, s.num_points, s.object_id, "
    "l.segment_id IS NOT NULL, l.pushable_forward, l.pushable_backward, l.pushable_left, "
    "l.pushable_right, l.liftable, l.graspable, l.labelled_by, l.labelled_at";
constexpr int kPointIndicesColumn = 31;
constexpr int kFeaturesColumn = 32;
constexpr const char* kSegmentFrom =
    " FROM segments s JOIN maps m ON m.id = s.map_id LEFT JOIN labels l ON l.segment_id = s.id ";

std::string SelectSegments(const char* extra_columns, const char* where) {
  return std::string("SELECT ") + kSegmentColumns + extra_columns + kSegmentFrom + where;
}

Vec3 Vec3At(const Statement& row, int col) {
  return {static_cast<float>(row.Real(col)), static_cast<float>(row.Real(col + 1)),
          static_cast<float>(row.Real(col + 2))};
}

SegmentRecord SegmentFromRow(const Statement& row) {
  SegmentRecord segment;
  segment.id = row.Int(0);
  segment.scan_id = row.Int(1);
  segment.map = row.Text(2);
  segment.index_in_scan = static_cast<int32_t>(row.Int(3));
  for (int i = 0; i < kNumLabels; ++i) {
    segment.probabilities[i] = static_cast<float>(row.Real(4 + i));
  }
  segment.entropy = row.Real(10);
  segment.centroid = Vec3At(row, 11);
  segment.bbox_min = Vec3At(row, 14);
  segment.bbox_max = Vec3At(row, 17);
  segment.num_points = static_cast<uint32_t>(row.Int(20));
  if (!row.IsNull(21)) segment.object_id = row.Int(21);
  if (row.Int(22) != 0) {
    LabelRecord labels;
    for (int i = 0; i < kNumLabels; ++i) labels.labels[i] = row.Int(23 + i) != 0;
    labels.by = row.Text(29);
    labels.at = row.Text(30);
    segment.labels = labels;
  }
  return segment;
}

Status ReadFeatures(const Statement& row, int col, SegmentRecord& segment) {
  Result<std::vector<float>> features =
      UnpackFloat32(row.Blob(col), "features of segment " + std::to_string(segment.id));
  if (!features.ok()) return features.status();
  segment.features = std::move(features).value();
  return Status::Ok();
}

Status ReadPointIndices(const Statement& row, int col, SegmentRecord& segment) {
  Result<std::vector<uint32_t>> indices =
      UnpackUint32(row.Blob(col), "point indices of segment " + std::to_string(segment.id));
  if (!indices.ok()) return indices.status();
  segment.point_indices = std::move(indices).value();
  return Status::Ok();
}

// Steps through every row, reading each with read(row) into the list.
template <typename ReadRow>
Result<std::vector<SegmentRecord>> CollectSegments(Statement& stmt, ReadRow read_row) {
  std::vector<SegmentRecord> segments;
  while (true) {
    Result<bool> row = stmt.Next();
    if (!row.ok()) return row.status();
    if (!row.value()) return segments;
    SegmentRecord segment = SegmentFromRow(stmt);
    Status status = read_row(stmt, segment);
    if (!status.ok()) return status;
    segments.push_back(std::move(segment));
  }
}

void BindProbabilities(Statement& stmt, int first, const LabelProbabilities& p) {
  for (int i = 0; i < kNumLabels; ++i) stmt.Bind(first + i, static_cast<double>(p[i]));
}

void BindVec3(Statement& stmt, int first, const Vec3& v) {
  for (int i = 0; i < 3; ++i) stmt.Bind(first + i, static_cast<double>(v[i]));
}

}  // namespace

Status SegmentNotFound(int64_t id, const std::string& map) {
  return Status(ErrorCode::kNotFound,
                "segment " + std::to_string(id) + " not found in map '" + map + "'");
}

Status CheckSegmentInMap(Connection& connection, int64_t map_id, const std::string& map,
                         int64_t id) {
  Result<Statement> stmt = connection.Prepare("SELECT 1 FROM segments WHERE id = ? AND map_id = ?");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, id).Bind(2, map_id);
  Result<bool> row = stmt->Next();
  if (!row.ok()) return row.status();
  return row.value() ? Status::Ok() : SegmentNotFound(id, map);
}

Status WriteSegment(Connection& connection, int64_t map_id, SegmentRecord& segment) {
  Result<Statement> stmt = connection.Prepare(
      "INSERT INTO segments (scan_id, map_id, index_in_scan, p_pushable_forward, "
      "p_pushable_backward, p_pushable_left, p_pushable_right, p_liftable, p_graspable, entropy, "
      "centroid_x, centroid_y, centroid_z, bbox_min_x, bbox_min_y, bbox_min_z, bbox_max_x, "
      "bbox_max_y, bbox_max_z, num_points, object_id, point_indices, features) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, segment.scan_id).Bind(2, map_id).Bind(3, int64_t{segment.index_in_scan});
  BindProbabilities(*stmt, 4, segment.probabilities);
  stmt->Bind(10, segment.entropy);
  BindVec3(*stmt, 11, segment.centroid);
  BindVec3(*stmt, 14, segment.bbox_min);
  BindVec3(*stmt, 17, segment.bbox_max);
  stmt->Bind(20, int64_t{segment.num_points});
  if (segment.object_id) {
    stmt->Bind(21, *segment.object_id);
  } else {
    stmt->BindNull(21);
  }
  stmt->BindBlob(22, PackUint32(segment.point_indices));
  stmt->BindBlob(23, PackFloat32(segment.features));
  Status status = stmt->Run();
  if (!status.ok()) return status;
  segment.id = connection.LastInsertId();
  if (segment.labels) return WriteLabels(connection, segment.id, *segment.labels);
  return Status::Ok();
}

Status WriteLabels(Connection& connection, int64_t segment_id, const LabelRecord& labels) {
  Result<Statement> stmt = connection.Prepare(
      "INSERT INTO labels (segment_id, pushable_forward, pushable_backward, pushable_left, "
      "pushable_right, liftable, graspable, labelled_by, labelled_at) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?) ON CONFLICT (segment_id) DO UPDATE SET "
      "pushable_forward = excluded.pushable_forward, "
      "pushable_backward = excluded.pushable_backward, pushable_left = excluded.pushable_left, "
      "pushable_right = excluded.pushable_right, liftable = excluded.liftable, "
      "graspable = excluded.graspable, labelled_by = excluded.labelled_by, "
      "labelled_at = excluded.labelled_at");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, segment_id);
  for (int i = 0; i < kNumLabels; ++i) stmt->Bind(2 + i, int64_t{labels.labels[i] ? 1 : 0});
  stmt->BindText(8, labels.by.empty() ? "anonymous" : labels.by);
  stmt->BindText(9, labels.at.empty() ? NowRfc3339() : labels.at);
  return stmt->Run();
}

Result<std::vector<SegmentRecord>> ReadSegments(Connection& connection, int64_t map_id) {
  Result<Statement> stmt =
      connection.Prepare(SelectSegments("", "WHERE s.map_id = ? ORDER BY s.id"));
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, map_id);
  return CollectSegments(*stmt, [](const Statement&, SegmentRecord&) { return Status::Ok(); });
}

Result<SegmentRecord> ReadSegment(Connection& connection, const std::string& map, int64_t id) {
  Result<Statement> stmt = connection.Prepare(
      SelectSegments(", s.point_indices, s.features", "WHERE s.id = ? AND m.name = ?"));
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, id).BindText(2, map);
  Result<std::vector<SegmentRecord>> found =
      CollectSegments(*stmt, [](const Statement& row, SegmentRecord& segment) {
        Status status = ReadPointIndices(row, kPointIndicesColumn, segment);
        return status.ok() ? ReadFeatures(row, kFeaturesColumn, segment) : status;
      });
  if (!found.ok()) return found.status();
  if (found->empty()) return SegmentNotFound(id, map);
  return std::move(found->front());
}

Result<bool> WriteScore(Connection& connection, const SegmentScore& score) {
  Result<Statement> stmt = connection.Prepare(
      "UPDATE segments SET p_pushable_forward = ?, p_pushable_backward = ?, p_pushable_left = ?, "
      "p_pushable_right = ?, p_liftable = ?, p_graspable = ?, entropy = ? WHERE id = ?");
  if (!stmt.ok()) return stmt.status();
  BindProbabilities(*stmt, 1, score.probabilities);
  stmt->Bind(7, score.entropy).Bind(8, score.segment_id);
  Status status = stmt->Run();
  if (!status.ok()) return status;
  return connection.Changes() > 0;
}

Result<std::vector<SegmentRecord>> ReadFeaturesAfter(Connection& connection, int64_t after_id) {
  Result<Statement> stmt = connection.Prepare(
      "SELECT s.id, s.scan_id, m.name, s.features FROM segments s JOIN maps m ON m.id = s.map_id "
      "WHERE s.id > ? ORDER BY s.id");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, after_id);
  std::vector<SegmentRecord> segments;
  while (true) {
    Result<bool> row = stmt->Next();
    if (!row.ok()) return row.status();
    if (!row.value()) return segments;
    SegmentRecord segment;
    segment.id = stmt->Int(0);
    segment.scan_id = stmt->Int(1);
    segment.map = stmt->Text(2);
    Status status = ReadFeatures(*stmt, 3, segment);
    if (!status.ok()) return status;
    segments.push_back(std::move(segment));
  }
}

Result<std::vector<SegmentRecord>> ReadLabelled(Connection& connection,
                                                std::optional<int64_t> map_id) {
  const char* where = map_id ? "WHERE l.segment_id IS NOT NULL AND s.map_id = ? ORDER BY s.id"
                             : "WHERE l.segment_id IS NOT NULL ORDER BY s.id";
  Result<Statement> stmt = connection.Prepare(SelectSegments(", NULL, s.features", where));
  if (!stmt.ok()) return stmt.status();
  if (map_id) stmt->Bind(1, *map_id);
  return CollectSegments(*stmt, [](const Statement& row, SegmentRecord& segment) {
    return ReadFeatures(row, kFeaturesColumn, segment);
  });
}

}  // namespace affmap::store::internal
