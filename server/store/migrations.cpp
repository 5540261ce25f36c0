#include "store/migrations.h"

#include <string>

#include "store/transaction.h"

namespace affmap::store::internal {
namespace {

// Migration 1: the whole first schema. Maps are referenced by their integer id; every id that
// the API shows is an AUTOINCREMENT key, so ids of deleted rows are never handed out again.
constexpr const char* kSchemaV1 = R"sql(
CREATE TABLE maps (
  id           INTEGER PRIMARY KEY AUTOINCREMENT,
  name         TEXT NOT NULL UNIQUE,
  resolution_m REAL NOT NULL,
  max_range_m  REAL NOT NULL,
  created_at   TEXT NOT NULL
);

CREATE TABLE scans (
  id               INTEGER PRIMARY KEY AUTOINCREMENT,
  map_id           INTEGER NOT NULL REFERENCES maps(id),
  name             TEXT NOT NULL,
  captured_at      TEXT NOT NULL,
  received_at      TEXT NOT NULL,
  format           TEXT NOT NULL,
  sensor_pose_json TEXT NOT NULL,
  base_pose_json   TEXT NOT NULL,
  width            INTEGER NOT NULL,
  height           INTEGER NOT NULL,
  num_points       INTEGER NOT NULL,
  num_segments     INTEGER NOT NULL,
  bytes            INTEGER NOT NULL,
  timings_json     TEXT NOT NULL,
  model_id         INTEGER NOT NULL,
  cloud_codec      TEXT NOT NULL CHECK (cloud_codec IN ('lzf', 'raw')),
  cloud_raw_size   INTEGER NOT NULL,
  -- The large columns come last so that listing scans never walks their overflow pages.
  point_segment    BLOB NOT NULL,   -- int32 little-endian per uploaded point
  cloud            BLOB NOT NULL    -- the uploaded file, compressed as cloud_codec says
);
CREATE INDEX scans_by_map ON scans(map_id, id);

CREATE TABLE segments (
  id                  INTEGER PRIMARY KEY AUTOINCREMENT,
  scan_id             INTEGER NOT NULL REFERENCES scans(id) ON DELETE CASCADE,
  map_id              INTEGER NOT NULL REFERENCES maps(id),
  index_in_scan       INTEGER NOT NULL,
  p_pushable_forward  REAL NOT NULL,
  p_pushable_backward REAL NOT NULL,
  p_pushable_left     REAL NOT NULL,
  p_pushable_right    REAL NOT NULL,
  p_liftable          REAL NOT NULL,
  p_graspable         REAL NOT NULL,
  entropy             REAL NOT NULL,
  centroid_x REAL NOT NULL, centroid_y REAL NOT NULL, centroid_z REAL NOT NULL,
  bbox_min_x REAL NOT NULL, bbox_min_y REAL NOT NULL, bbox_min_z REAL NOT NULL,
  bbox_max_x REAL NOT NULL, bbox_max_y REAL NOT NULL, bbox_max_z REAL NOT NULL,
  num_points          INTEGER NOT NULL,
  object_id           INTEGER,        -- objects(map_id, id) of the same map, or NULL
  point_indices       BLOB NOT NULL,  -- uint32 little-endian into the uploaded cloud
  features            BLOB NOT NULL,  -- float32 little-endian in the model's feature order
  UNIQUE (scan_id, index_in_scan)
);
CREATE INDEX segments_by_map ON segments(map_id, id);
CREATE INDEX segments_by_object ON segments(map_id, object_id);

CREATE TABLE labels (
  segment_id        INTEGER PRIMARY KEY REFERENCES segments(id) ON DELETE CASCADE,
  pushable_forward  INTEGER NOT NULL CHECK (pushable_forward IN (0, 1)),
  pushable_backward INTEGER NOT NULL CHECK (pushable_backward IN (0, 1)),
  pushable_left     INTEGER NOT NULL CHECK (pushable_left IN (0, 1)),
  pushable_right    INTEGER NOT NULL CHECK (pushable_right IN (0, 1)),
  liftable          INTEGER NOT NULL CHECK (liftable IN (0, 1)),
  graspable         INTEGER NOT NULL CHECK (graspable IN (0, 1)),
  labelled_by       TEXT NOT NULL,
  labelled_at       TEXT NOT NULL
);

-- Members are the segments whose object_id names the object (one object per segment).
CREATE TABLE objects (
  map_id              INTEGER NOT NULL REFERENCES maps(id),
  id                  INTEGER NOT NULL,
  p_pushable_forward  REAL NOT NULL,
  p_pushable_backward REAL NOT NULL,
  p_pushable_left     REAL NOT NULL,
  p_pushable_right    REAL NOT NULL,
  p_liftable          REAL NOT NULL,
  p_graspable         REAL NOT NULL,
  entropy             REAL NOT NULL,
  num_points          INTEGER NOT NULL,
  PRIMARY KEY (map_id, id)
) WITHOUT ROWID;

CREATE TABLE octrees (
  map_id       INTEGER PRIMARY KEY REFERENCES maps(id),
  last_scan_id INTEGER NOT NULL,
  saved_at     TEXT NOT NULL,
  bt           BLOB NOT NULL
);

CREATE TABLE models (
  id           INTEGER PRIMARY KEY AUTOINCREMENT,
  name         TEXT NOT NULL,
  source       TEXT NOT NULL,
  model_json   TEXT NOT NULL,
  metrics_json TEXT NOT NULL,
  created_at   TEXT NOT NULL,
  active       INTEGER NOT NULL DEFAULT 0 CHECK (active IN (0, 1))
);
CREATE UNIQUE INDEX models_one_active ON models(active) WHERE active = 1;

CREATE TABLE jobs (
  id          INTEGER PRIMARY KEY AUTOINCREMENT,
  kind        TEXT NOT NULL,
  state       TEXT NOT NULL CHECK (state IN ('queued', 'running', 'succeeded', 'failed')),
  progress    REAL NOT NULL,
  message     TEXT NOT NULL,
  params_json TEXT NOT NULL,
  result_json TEXT NOT NULL,
  error_json  TEXT NOT NULL,
  created_at  TEXT NOT NULL,
  updated_at  TEXT NOT NULL
);
CREATE INDEX jobs_unfinished ON jobs(state) WHERE state IN ('queued', 'running');
)sql";

// Add migration 2 as {2, "ALTER TABLE ..."} below; never edit one that has shipped.
constexpr Migration kMigrations[] = {
    {1, kSchemaV1},
};

// Applies one migration unless another process already did (checked under the write lock).
Status Apply(Connection& connection, const Migration& migration) {
  Transaction txn(connection, Transaction::Kind::kWrite);
  Status status = txn.Begin();
  if (!status.ok()) return status;
  Result<int64_t> current = connection.QueryInt("PRAGMA user_version");
  if (!current.ok()) return current.status();
  if (current.value() >= migration.version) return txn.Commit();
  status = connection.Exec(migration.sql);
  if (status.ok()) {
    status = connection.Exec("PRAGMA user_version = " + std::to_string(migration.version));
  }
  if (status.ok()) status = txn.Commit();
  if (status.ok()) return status;
  return Status(status.code(),
                "migration " + std::to_string(migration.version) + " failed: " + status.message());
}

}  // namespace

std::span<const Migration> AllMigrations() { return kMigrations; }

Result<int> Migrate(Connection& connection, std::span<const Migration> migrations) {
  Result<int64_t> current = connection.QueryInt("PRAGMA user_version");
  if (!current.ok()) return current.status();
  const int known = migrations.empty() ? 0 : migrations.back().version;
  if (current.value() > known) {
    return Status(ErrorCode::kConflict,
                  "database schema version " + std::to_string(current.value()) +
                      " is newer than this build knows (" + std::to_string(known) +
                      "); run a newer affmapd or restore a backup");
  }
  for (const Migration& migration : migrations) {
    if (migration.version <= current.value()) continue;
    Status status = Apply(connection, migration);
    if (!status.ok()) return status;
  }
  return known;
}

}  // namespace affmap::store::internal
