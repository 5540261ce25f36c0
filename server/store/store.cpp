// Store: opening, migration and the thin public methods; the SQL lives in *_queries.cpp.
#include "store/store.h"

#include <sqlite3.h>

#include <algorithm>

#include "store/map_queries.h"
#include "store/migrations.h"
#include "store/model_queries.h"
#include "store/object_queries.h"
#include "store/scan_queries.h"
#include "store/segment_queries.h"
#include "store/store_impl.h"

namespace affmap::store {

using internal::Connection;

namespace {

Result<std::string> QueryText(Connection& connection, std::string_view sql) {
  Result<internal::Statement> stmt = connection.Prepare(sql);
  if (!stmt.ok()) return stmt.status();
  Result<bool> row = stmt->Next();
  if (!row.ok()) return row.status();
  return row.value() ? stmt->Text(0) : std::string();
}

Result<std::unique_ptr<Connection>> OpenWriter(const StoreConfig& config) {
  auto writer = Connection::Open(config.path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                                 config.busy_timeout_ms);
  if (!writer.ok()) return writer.status();
  Connection& connection = **writer;
  Result<std::string> mode = QueryText(connection, "PRAGMA journal_mode = WAL");
  if (!mode.ok()) return mode.status();
  if (mode.value() != "wal") {
    return Status(ErrorCode::kIo,
                  "'" + config.path + "' cannot use WAL (journal mode '" + mode.value() + "')");
  }
  Status status = connection.Exec(config.synchronous_full ? "PRAGMA synchronous = FULL"
                                                          : "PRAGMA synchronous = NORMAL");
  if (status.ok()) status = connection.Exec("PRAGMA foreign_keys = ON");
  if (!status.ok()) return status;
  return writer;
}

Result<std::unique_ptr<internal::ReaderPool>> OpenReaders(const StoreConfig& config) {
  std::vector<std::unique_ptr<Connection>> readers;
  for (int i = 0; i < std::max(1, config.reader_connections); ++i) {
    auto reader = Connection::Open(config.path, SQLITE_OPEN_READWRITE, config.busy_timeout_ms);
    if (!reader.ok()) return reader.status();
    Status status = (*reader)->Exec("PRAGMA foreign_keys = ON; PRAGMA query_only = ON");
    if (!status.ok()) return status;
    readers.push_back(std::move(reader).value());
  }
  return std::make_unique<internal::ReaderPool>(std::move(readers));
}

}  // namespace

Result<std::unique_ptr<Store>> Store::Open(const StoreConfig& config) {
  if (config.path.empty()) return Status(ErrorCode::kInvalidArgument, "store path is empty");
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  auto writer = OpenWriter(config);
  if (!writer.ok()) return writer.status();
  impl->writer = std::move(writer).value();
  Result<int> version = internal::Migrate(*impl->writer, internal::AllMigrations());
  if (!version.ok()) return version.status();
  impl->schema_version = version.value();
  auto readers = OpenReaders(config);
  if (!readers.ok()) return readers.status();
  impl->readers = std::move(readers).value();
  return std::unique_ptr<Store>(new Store(std::move(impl)));
}

Store::Store(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Store::~Store() = default;

int Store::SchemaVersion() const { return impl_->schema_version; }

Result<MapRecord> Store::EnsureMap(const MapRecord& map) {
  return impl_->Write([&](Connection& c) -> Result<MapRecord> {
    Result<int64_t> id = internal::EnsureMapId(c, map);
    if (!id.ok()) return id.status();
    return internal::ReadMap(c, map.name);
  });
}

Result<MapRecord> Store::GetMap(const std::string& name) const {
  return impl_->Read([&](Connection& c) { return internal::ReadMap(c, name); });
}

Result<std::vector<MapRecord>> Store::ListMaps() const {
  return impl_->Read([&](Connection& c) { return internal::ReadMaps(c); });
}

Status Store::InsertScan(ScanRecord& scan, std::vector<SegmentRecord>& segments) {
  Status status =
      impl_->Write([&](Connection& c) { return internal::WriteScan(c, scan, segments); });
  if (!status.ok()) {  // rolled back: hand out no ids that do not exist
    scan.id = 0;
    for (SegmentRecord& segment : segments) segment.id = segment.scan_id = 0;
  }
  return status;
}

Result<ScanRecord> Store::GetScan(const std::string& map, int64_t id, ScanParts parts) const {
  return impl_->Read([&](Connection& c) { return internal::ReadScan(c, map, id, parts); });
}

Result<std::vector<ScanRecord>> Store::ListScans(const std::string& map, int limit, int offset,
                                                 int64_t* total) const {
  return impl_->Read(
      [&](Connection& c) { return internal::ReadScans(c, map, limit, offset, total); });
}

Result<std::vector<int64_t>> Store::ScanIds(const std::string& map) const {
  return impl_->Read([&](Connection& c) { return internal::ReadScanIds(c, map); });
}

Status Store::DeleteScan(const std::string& map, int64_t id) {
  return impl_->Write([&](Connection& c) { return internal::RemoveScan(c, map, id); });
}

Result<std::vector<SegmentRecord>> Store::ListSegments(const std::string& map) const {
  return impl_->Read([&](Connection& c) -> Result<std::vector<SegmentRecord>> {
    Result<int64_t> map_id = internal::FindMapId(c, map);
    if (!map_id.ok()) return map_id.status();
    return internal::ReadSegments(c, map_id.value());
  });
}

Result<SegmentRecord> Store::GetSegment(const std::string& map, int64_t id) const {
  return impl_->Read([&](Connection& c) { return internal::ReadSegment(c, map, id); });
}

Result<size_t> Store::ActivateRescored(const Rescore& rescore) {
  size_t written = 0;
  Status status = impl_->Write([&](Connection& c) {
    written = 0;
    for (const SegmentScore& score : rescore.scores) {
      Result<bool> found = internal::WriteScore(c, score);
      if (!found.ok()) return found.status();
      written += found.value();
    }
    for (int64_t scan_id : rescore.scan_ids) {
      if (Status set = internal::WriteScanModel(c, scan_id, rescore.model_id); !set.ok()) {
        return set;
      }
    }
    return internal::ActivateModel(c, rescore.model_id);
  });
  if (!status.ok()) return status;
  return written;
}

Result<std::vector<SegmentRecord>> Store::SegmentFeatures(int64_t after_id) const {
  return impl_->Read([&](Connection& c) { return internal::ReadFeaturesAfter(c, after_id); });
}

Status Store::PutLabels(const std::string& map, const std::vector<int64_t>& segment_ids,
                        const LabelRecord& labels) {
  return impl_->Write([&](Connection& c) {
    Result<int64_t> map_id = internal::FindMapId(c, map);
    if (!map_id.ok()) return map_id.status();
    for (int64_t id : segment_ids) {
      Status status = internal::CheckSegmentInMap(c, map_id.value(), map, id);
      if (status.ok()) status = internal::WriteLabels(c, id, labels);
      if (!status.ok()) return status;
    }
    return Status::Ok();
  });
}

Result<std::vector<SegmentRecord>> Store::LabelledSegments(
    const std::vector<std::string>& maps) const {
  return impl_->Read([&](Connection& c) -> Result<std::vector<SegmentRecord>> {
    if (maps.empty()) return internal::ReadLabelled(c, std::nullopt);
    std::vector<SegmentRecord> all;
    for (const std::string& map : maps) {
      Result<int64_t> map_id = internal::FindMapId(c, map);
      if (!map_id.ok()) return map_id.status();
      Result<std::vector<SegmentRecord>> some = internal::ReadLabelled(c, map_id.value());
      if (!some.ok()) return some.status();
      for (SegmentRecord& segment : some.value()) all.push_back(std::move(segment));
    }
    return all;
  });
}

Status Store::ReplaceObjects(const std::string& map, const std::vector<ObjectRecord>& objects) {
  return impl_->Write([&](Connection& c) {
    Result<int64_t> map_id = internal::FindMapId(c, map);
    if (!map_id.ok()) return map_id.status();
    return internal::WriteObjects(c, map_id.value(), map, objects);
  });
}

Status Store::UpdateObjects(const std::string& map, const std::vector<ObjectRecord>& upserts,
                           const std::vector<int64_t>& removed) {
  return impl_->Write([&](Connection& c) {
    Result<int64_t> map_id = internal::FindMapId(c, map);
    if (!map_id.ok()) return map_id.status();
    return internal::WriteObjectChanges(c, map_id.value(), map, upserts, removed);
  });
}

Result<std::vector<ObjectRecord>> Store::ListObjects(const std::string& map) const {
  return impl_->Read([&](Connection& c) -> Result<std::vector<ObjectRecord>> {
    Result<int64_t> map_id = internal::FindMapId(c, map);
    if (!map_id.ok()) return map_id.status();
    return internal::ReadObjects(c, map_id.value(), map);
  });
}

Status Store::SaveOctree(const std::string& map, const std::string& bt_bytes,
                         int64_t last_scan_id) {
  return impl_->Write([&](Connection& c) {
    Result<int64_t> map_id = internal::FindMapId(c, map);
    if (!map_id.ok()) return map_id.status();
    return internal::WriteOctree(c, map_id.value(), bt_bytes, last_scan_id);
  });
}

Result<std::pair<std::string, int64_t>> Store::LoadOctree(const std::string& map) const {
  return impl_->Read([&](Connection& c) -> Result<std::pair<std::string, int64_t>> {
    Result<int64_t> map_id = internal::FindMapId(c, map);
    if (!map_id.ok()) return map_id.status();
    return internal::ReadOctree(c, map_id.value(), map);
  });
}

Result<int64_t> Store::InsertModel(const ModelRecord& model) {
  return impl_->Write([&](Connection& c) { return internal::WriteModel(c, model); });
}

Result<ModelRecord> Store::GetModel(int64_t id) const {
  return impl_->Read([&](Connection& c) { return internal::ReadModel(c, id); });
}

Result<std::vector<ModelRecord>> Store::ListModels() const {
  return impl_->Read([&](Connection& c) { return internal::ReadModels(c); });
}

Status Store::SetActiveModel(int64_t id) {
  return impl_->Write([&](Connection& c) { return internal::ActivateModel(c, id); });
}

Result<int64_t> Store::ActiveModelId() const {
  return impl_->Read([&](Connection& c) { return internal::ReadActiveModelId(c); });
}

Result<int64_t> Store::InsertJob(const JobRecord& job) {
  return impl_->Write([&](Connection& c) { return internal::WriteJob(c, job); });
}

Status Store::UpdateJob(const JobRecord& job) {
  return impl_->Write([&](Connection& c) { return internal::RewriteJob(c, job); });
}

Result<JobRecord> Store::GetJob(int64_t id) const {
  return impl_->Read([&](Connection& c) { return internal::ReadJob(c, id); });
}

Status Store::FailUnfinishedJobs(const std::string& at) {
  return impl_->Write([&](Connection& c) { return internal::FailUnfinished(c, at); });
}

Result<std::string> Store::IntegrityCheck() const {
  internal::ReaderLease reader = impl_->readers->Acquire();
  Result<internal::Statement> stmt = reader->Prepare("PRAGMA integrity_check");
  if (!stmt.ok()) return stmt.status();
  std::string report;
  while (true) {
    Result<bool> row = stmt->Next();
    if (!row.ok()) return row.status();
    if (!row.value()) return report;
    if (!report.empty()) report += "\n";
    report += stmt->Text(0);
  }
}

Status Store::Checkpoint() {
  std::lock_guard lock(impl_->writer_mutex);
  sqlite3* db = impl_->writer->raw();
  const int rc =
      sqlite3_wal_checkpoint_v2(db, nullptr, SQLITE_CHECKPOINT_PASSIVE, nullptr, nullptr);
  if (rc != SQLITE_OK) return impl_->writer->Error(rc, "checkpoint");
  return Status::Ok();
}

}  // namespace affmap::store
