#include "store/scan_queries.h"

#include "store/blob_codec.h"
#include "store/clock.h"
#include "store/map_queries.h"
#include "store/segment_queries.h"

namespace affmap::store::internal {
namespace {

// Columns 0..16 read by ScanFromRow; 17..19 are codec, raw size and the blob when asked for.
constexpr const char* kScanColumns =
    "s.id, m.name, s.name, s.captured_at, s.received_at, s.format, s.sensor_pose_json, "
    "s.base_pose_json, s.width, s.height, s.num_points, s.num_segments, s.bytes, s.timings_json, "
    "s.model_id";

ScanRecord ScanFromRow(const Statement& row) {
  ScanRecord scan;
  scan.id = row.Int(0);
  scan.map = row.Text(1);
  scan.name = row.Text(2);
  scan.captured_at = row.Text(3);
  scan.received_at = row.Text(4);
  scan.format = row.Text(5);
  scan.sensor_pose_json = row.Text(6);
  scan.base_pose_json = row.Text(7);
  scan.width = static_cast<uint32_t>(row.Int(8));
  scan.height = static_cast<uint32_t>(row.Int(9));
  scan.num_points = static_cast<uint32_t>(row.Int(10));
  scan.num_segments = static_cast<uint32_t>(row.Int(11));
  scan.bytes = static_cast<uint64_t>(row.Int(12));
  scan.timings_json = row.Text(13);
  scan.model_id = row.Int(14);
  return scan;
}

Status ScanNotFound(int64_t id, const std::string& map) {
  return Status(ErrorCode::kNotFound,
                "scan " + std::to_string(id) + " not found in map '" + map + "'");
}

Status InsertScanRow(Connection& connection, int64_t map_id, ScanRecord& scan) {
  Result<Statement> stmt = connection.Prepare(
      "INSERT INTO scans (map_id, name, captured_at, received_at, format, sensor_pose_json, "
      "base_pose_json, width, height, num_points, num_segments, bytes, timings_json, model_id, "
      "cloud_codec, cloud_raw_size, point_segment, cloud) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!stmt.ok()) return stmt.status();
  const StoredCloud cloud = CompressCloud(scan.cloud_bytes);
  stmt->Bind(1, map_id).BindText(2, scan.name).BindText(3, scan.captured_at);
  stmt->BindText(4, scan.received_at).BindText(5, scan.format);
  stmt->BindText(6, scan.sensor_pose_json).BindText(7, scan.base_pose_json);
  stmt->Bind(8, int64_t{scan.width}).Bind(9, int64_t{scan.height});
  stmt->Bind(10, int64_t{scan.num_points}).Bind(11, int64_t{scan.num_segments});
  stmt->Bind(12, static_cast<int64_t>(scan.bytes)).BindText(13, scan.timings_json);
  stmt->Bind(14, scan.model_id).BindText(15, cloud.codec);
  stmt->Bind(16, static_cast<int64_t>(scan.cloud_bytes.size()));
  stmt->BindBlob(17, PackInt32(scan.point_segment)).BindBlob(18, cloud.bytes);
  Status status = stmt->Run();
  if (status.ok()) scan.id = connection.LastInsertId();
  return status;
}

Status ReadParts(Connection& connection, ScanParts parts, ScanRecord& scan) {
  Result<Statement> stmt = connection.Prepare(
      "SELECT cloud_codec, cloud_raw_size, point_segment, cloud FROM scans WHERE id = ?");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, scan.id);
  Result<bool> row = stmt->Next();
  if (!row.ok()) return row.status();
  if (!row.value()) return ScanNotFound(scan.id, scan.map);
  if (parts.point_segment) {
    Result<std::vector<int32_t>> point_segment =
        UnpackInt32(stmt->Blob(2), "point_segment of scan " + std::to_string(scan.id));
    if (!point_segment.ok()) return point_segment.status();
    scan.point_segment = std::move(point_segment).value();
  }
  if (parts.cloud) {
    Result<std::string> cloud =
        DecompressCloud(stmt->Text(0), stmt->Blob(3), static_cast<uint64_t>(stmt->Int(1)));
    if (!cloud.ok()) return cloud.status();
    scan.cloud_bytes = std::move(cloud).value();
  }
  return Status::Ok();
}

}  // namespace

Status WriteScan(Connection& connection, ScanRecord& scan, std::vector<SegmentRecord>& segments) {
  MapRecord defaults;
  defaults.name = scan.map;
  Result<int64_t> map_id = EnsureMapId(connection, defaults);
  if (!map_id.ok()) return map_id.status();
  if (scan.received_at.empty()) scan.received_at = NowRfc3339();
  if (scan.bytes == 0) scan.bytes = scan.cloud_bytes.size();
  if (scan.num_segments == 0) scan.num_segments = static_cast<uint32_t>(segments.size());
  Status status = InsertScanRow(connection, map_id.value(), scan);
  for (size_t i = 0; status.ok() && i < segments.size(); ++i) {
    segments[i].scan_id = scan.id;
    segments[i].map = scan.map;
    status = WriteSegment(connection, map_id.value(), segments[i]);
  }
  return status;
}

Result<ScanRecord> ReadScan(Connection& connection, const std::string& map, int64_t id,
                            ScanParts parts) {
  Result<Statement> stmt = connection.Prepare(
      std::string("SELECT ") + kScanColumns +
      " FROM scans s JOIN maps m ON m.id = s.map_id WHERE s.id = ? AND m.name = ?");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, id).BindText(2, map);
  Result<bool> row = stmt->Next();
  if (!row.ok()) return row.status();
  if (!row.value()) return ScanNotFound(id, map);
  ScanRecord scan = ScanFromRow(*stmt);
  if (parts.cloud || parts.point_segment) {
    Status status = ReadParts(connection, parts, scan);
    if (!status.ok()) return status;
  }
  return scan;
}

Result<std::vector<ScanRecord>> ReadScans(Connection& connection, const std::string& map, int limit,
                                          int offset, int64_t* total) {
  Result<int64_t> map_id = FindMapId(connection, map);
  if (!map_id.ok()) return map_id.status();
  if (total != nullptr) {
    Result<Statement> count = connection.Prepare("SELECT COUNT(*) FROM scans WHERE map_id = ?");
    if (!count.ok()) return count.status();
    count->Bind(1, map_id.value());
    Result<bool> row = count->Next();
    if (!row.ok()) return row.status();
    *total = count->Int(0);
  }
  Result<Statement> stmt = connection.Prepare(
      std::string("SELECT ") + kScanColumns +
      " FROM scans s JOIN maps m ON m.id = s.map_id WHERE s.map_id = ? ORDER BY s.id "
      "LIMIT ? OFFSET ?");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, map_id.value()).Bind(2, int64_t{limit < 0 ? -1 : limit});
  stmt->Bind(3, int64_t{offset < 0 ? 0 : offset});
  std::vector<ScanRecord> scans;
  while (true) {
    Result<bool> row = stmt->Next();
    if (!row.ok()) return row.status();
    if (!row.value()) return scans;
    scans.push_back(ScanFromRow(*stmt));
  }
}

Result<std::vector<int64_t>> ReadScanIds(Connection& connection, const std::string& map) {
  Result<int64_t> map_id = FindMapId(connection, map);
  if (!map_id.ok()) return map_id.status();
  Result<Statement> stmt = connection.Prepare("SELECT id FROM scans WHERE map_id = ? ORDER BY id");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, map_id.value());
  std::vector<int64_t> ids;
  while (true) {
    Result<bool> row = stmt->Next();
    if (!row.ok()) return row.status();
    if (!row.value()) return ids;
    ids.push_back(stmt->Int(0));
  }
}

Status WriteScanModel(Connection& connection, int64_t scan_id, int64_t model_id) {
  Result<Statement> stmt = connection.Prepare("UPDATE scans SET model_id = ? WHERE id = ?");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, model_id).Bind(2, scan_id);
  return stmt->Run();
}

Status RemoveScan(Connection& connection, const std::string& map, int64_t id) {
  Result<Statement> stmt = connection.Prepare(
      "DELETE FROM scans WHERE id = ? AND map_id = (SELECT id FROM maps WHERE name = ?)");
  if (!stmt.ok()) return stmt.status();
  stmt->Bind(1, id).BindText(2, map);
  Status status = stmt->Run();
  if (!status.ok()) return status;
  if (connection.Changes() == 0) return ScanNotFound(id, map);
  return Status::Ok();
}

}  // namespace affmap::store::internal
