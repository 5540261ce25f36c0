// The server's durable state in one SQLite file (WAL): maps, scans (their uploaded bytes,
// compressed), segments, human labels, objects, models, jobs and map octree snapshots.
// The only module that includes sqlite3.h. Thread-safe: one writer connection behind a mutex,
// and a small pool of reader connections so that reads never wait for a write.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/labels.h"
#include "core/status.h"

namespace affmap::store {

/// How the store opens its file.
struct StoreConfig {
  std::string path;              ///< the database file; its folder must exist
  int busy_timeout_ms = 5000;    ///< how long a statement waits for a lock
  bool synchronous_full = true;  ///< PRAGMA synchronous = FULL (else NORMAL)
  int reader_connections = 4;    ///< size of the reader pool
};

/// A 3-vector of floats (metres, map frame unless named otherwise).
using Vec3 = std::array<float, 3>;

/// A map: one global frame.
struct MapRecord {
  std::string name;
  double resolution_m = 0.05;
  double max_range_m = 5.0;
  std::string created_at;  ///< RFC 3339 UTC
};

/// One uploaded scan. Poses are stored as their JSON text ({"t": [...], "q": [...]}).
struct ScanRecord {
  int64_t id = 0;  ///< set by InsertScan
  std::string map;
  std::string name;
  std::string captured_at;
  std::string received_at;
  std::string format;  ///< "pcd" or "ply"
  std::string sensor_pose_json;
  std::string base_pose_json;
  uint32_t width = 0, height = 0;
  uint32_t num_points = 0;
  uint32_t num_segments = 0;
  uint64_t bytes = 0;                  ///< size of the uploaded cloud
  std::string timings_json;            ///< {"stage": ms}
  int64_t model_id = 0;                ///< the model that scored it
  std::string cloud_bytes;             ///< the uploaded file; filled only when asked for
  std::vector<int32_t> point_segment;  ///< segment index_in_scan per point, -1 none; when asked
};

/// Ground truth from a person.
struct LabelRecord {
  LabelTruth labels{};
  std::string by;  ///< token name or "anonymous"
  std::string at;  ///< RFC 3339 UTC
};

/// One segment of a scan (centroid and bbox in the map frame).
struct SegmentRecord {
  int64_t id = 0;  ///< global; set by InsertScan
  int64_t scan_id = 0;
  std::string map;
  int32_t index_in_scan = 0;  ///< the pipeline's segment id within the scan
  LabelProbabilities probabilities{};
  double entropy = 0;
  Vec3 centroid{};
  Vec3 bbox_min{}, bbox_max{};
  uint32_t num_points = 0;
  std::optional<int64_t> object_id;
  std::optional<LabelRecord> labels;
  std::vector<uint32_t> point_indices;  ///< into the uploaded cloud; filled only when asked
  std::vector<float> features;          ///< in the model's feature order; filled only when asked
};

/// An object merged across views.
struct ObjectRecord {
  int64_t id = 0;  ///< stable within the map (the merge's id); unique with the map name
  std::string map;
  LabelProbabilities probabilities{};
  double entropy = 0;
  int64_t num_points = 0;
  std::vector<int64_t> member_segments;
};

/// A trained or imported model.
struct ModelRecord {
  int64_t id = 0;
  std::string name;
  std::string source;        ///< "embedded", "trained" or "file"
  std::string model_json;    ///< the affmap-model file
  std::string metrics_json;  ///< Table II JSON, or "" when none
  std::string created_at;
  bool active = false;
};

/// A background job (training).
struct JobRecord {
  int64_t id = 0;
  std::string kind;   ///< "train"
  std::string state;  ///< "queued", "running", "succeeded", "failed"
  double progress = 0;
  std::string message;
  std::string params_json;
  std::string result_json;  ///< "" until succeeded
  std::string error_json;   ///< "" unless failed
  std::string created_at, updated_at;
};

/// Which parts of a scan to read.
struct ScanParts {
  bool cloud = false;
  bool point_segment = false;
};

/// New probabilities of one segment (re-scoring).
struct SegmentScore {
  int64_t segment_id = 0;
  LabelProbabilities probabilities{};
  double entropy = 0;
};

/// One model's scores for stored segments, and the scans those segments belong to.
struct Rescore {
  int64_t model_id = 0;              ///< the model that scored them
  std::vector<SegmentScore> scores;  ///< one per re-scored segment
  std::vector<int64_t> scan_ids;     ///< the scans holding those segments
};

/// The store. Every method returns kNotFound for a missing map/scan/segment/model/job (except
/// ActivateRescored, which skips segments and scans deleted meanwhile),
/// kIo for SQLite failures, kNoSpace when the disk is full (SQLITE_FULL, or an I/O error with
/// ENOSPC), kUnavailable when the database stays locked past busy_timeout_ms, and kInvalidValue
/// when values break a constraint (e.g. two segments of one scan with the same index_in_scan).
/// Every writing method is one transaction: on any error nothing of it is visible.
class Store {
 public:
  /// Opens (creating if needed) and migrates the database to the current schema version;
  /// kConflict when the file's schema is newer than this build knows.
  static Result<std::unique_ptr<Store>> Open(const StoreConfig& config);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  /// The schema version after migration (PRAGMA user_version).
  int SchemaVersion() const;

  // Maps.
  /// Creates the map if absent; returns the stored record (existing settings win).
  Result<MapRecord> EnsureMap(const MapRecord& map);
  Result<MapRecord> GetMap(const std::string& name) const;
  Result<std::vector<MapRecord>> ListMaps() const;

  // Scans and their segments.
  /// Writes the scan (cloud_bytes compressed) and its segments in one durable transaction,
  /// creating the map with defaults when absent. Sets scan.id and each segment's id, scan_id
  /// and map; fills received_at (now), bytes and num_segments when left empty or 0. On failure
  /// the ids are reset to 0.
  Status InsertScan(ScanRecord& scan, std::vector<SegmentRecord>& segments);
  Result<ScanRecord> GetScan(const std::string& map, int64_t id, ScanParts parts = {}) const;
  /// Scans of a map by id ascending (limit < 0: all); *total, when not null, set to the count.
  Result<std::vector<ScanRecord>> ListScans(const std::string& map, int limit, int offset,
                                            int64_t* total) const;
  /// Ids of every scan of a map, ascending.
  Result<std::vector<int64_t>> ScanIds(const std::string& map) const;
  /// Deletes a scan with its segments and their labels.
  Status DeleteScan(const std::string& map, int64_t id);

  /// Every segment of a map (no point indices, no features), id ascending: the read model.
  Result<std::vector<SegmentRecord>> ListSegments(const std::string& map) const;
  /// One segment with its point indices and features.
  Result<SegmentRecord> GetSegment(const std::string& map, int64_t id) const;
  /// In one transaction: replaces the probabilities and entropy of the segments, records the
  /// model as the one whose scores the scans carry (their model_id) and makes it the active
  /// model. Segments and scans deleted since they were read are skipped; a missing model is
  /// kNotFound. Returns how many segments were written.
  Result<size_t> ActivateRescored(const Rescore& rescore);
  /// Every segment of every map whose id is above after_id, with id, scan, map and features
  /// only, id ascending: for re-scoring (ids only grow, so after_id picks the newer ones).
  Result<std::vector<SegmentRecord>> SegmentFeatures(int64_t after_id = 0) const;

  // Labels.
  /// Sets the labels of segments (all in one map) in one transaction.
  Status PutLabels(const std::string& map, const std::vector<int64_t>& segment_ids,
                   const LabelRecord& labels);
  /// Labelled segments (features filled, labels set) of the given maps (all maps when empty).
  Result<std::vector<SegmentRecord>> LabelledSegments(const std::vector<std::string>& maps) const;

  // Objects.
  /// Replaces the objects of a map and every segment's object_id in one transaction.
  /// kNotFound for a member that is not a segment of the map; kInvalidValue for a segment named
  /// by two objects or an object id given twice.
  Status ReplaceObjects(const std::string& map, const std::vector<ObjectRecord>& objects);
  /// The objects of a map by id, each with its member segments in ascending id.
  /// In one transaction: drops the objects `removed`, replaces or adds `upserts` (their rows
  /// and members); every other object of the map stays as it is.
  Status UpdateObjects(const std::string& map, const std::vector<ObjectRecord>& upserts,
                       const std::vector<int64_t>& removed);
  Result<std::vector<ObjectRecord>> ListObjects(const std::string& map) const;

  // Map octree snapshots.
  /// Stores the map's octree snapshot (OccupancyMap::WriteSnapshot) as of every scan with
  /// id <= last_scan_id; the map must exist.
  Status SaveOctree(const std::string& map, const std::string& bt_bytes, int64_t last_scan_id);
  /// The stored octree and its last_scan_id, or kNotFound.
  Result<std::pair<std::string, int64_t>> LoadOctree(const std::string& map) const;

  // Models.
  Result<int64_t> InsertModel(const ModelRecord& model);
  Result<ModelRecord> GetModel(int64_t id) const;
  /// Every model, id ascending (model_json left empty).
  Result<std::vector<ModelRecord>> ListModels() const;
  /// Marks one model active (and no other).
  Status SetActiveModel(int64_t id);
  /// The active model's id, or kNotFound when none.
  Result<int64_t> ActiveModelId() const;

  // Jobs.
  Result<int64_t> InsertJob(const JobRecord& job);
  Status UpdateJob(const JobRecord& job);
  Result<JobRecord> GetJob(int64_t id) const;
  /// Marks jobs left queued or running by a previous process as failed, with error_json
  /// {"code": "unavailable", "message": "interrupted: ..."} and updated_at = at.
  Status FailUnfinishedJobs(const std::string& at);

  /// PRAGMA integrity_check: "ok" or the problems found.
  Result<std::string> IntegrityCheck() const;
  /// Runs a WAL checkpoint (PASSIVE).
  Status Checkpoint();

 private:
  struct Impl;
  explicit Store(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace affmap::store
