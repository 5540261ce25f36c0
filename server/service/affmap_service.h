// The server's core, below HTTP: uploads through the pipeline into the store and the maps,
// queries from the read models, labels, training jobs and models. The API layer is a thin
// translation of HTTP to these calls; tests drive it directly too.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "grouping/kmeans_tree.h"
#include "learning/prior_shift.h"
#include "service/map_state.h"
#include "service/model_swap_gate.h"
#include "service/pipeline_runtime.h"
#include "service/service_config.h"
#include "service/worker_pool.h"
#include "store/store.h"

namespace affmap {

struct LabelledRows;
struct ModelFile;
namespace internal {
struct TrainingRows;
}

/// One scan upload: the cloud file's bytes and the meta JSON of the API.
struct UploadRequest {
  std::string map;
  std::string cloud_bytes;
  nlohmann::json meta = nlohmann::json::object();
};

/// What a stored upload reports.
struct UploadResult {
  int64_t id = 0;
  std::string map;
  uint32_t num_points = 0;
  uint32_t num_segments = 0;
  StageTimings timings_ms;
};

/// A map with its counts.
struct MapInfo {
  store::MapRecord record;
  int64_t num_scans = 0;
  size_t num_segments = 0;
  size_t num_objects = 0;
  size_t octree_pending_scans = 0;  ///< acknowledged scans not yet in the octree
};

/// A segment with its features by name.
struct SegmentDetail {
  SegmentSummary summary;
  std::vector<std::pair<std::string, float>> features;
};

/// What a training job learns from.
struct TrainRequest {
  std::string name;
  std::vector<std::string> maps;  ///< labelled segments of these maps
  bool use_labelled = false;      ///< true when "maps" was given
  std::optional<std::pair<uint64_t, uint64_t>> synthetic_seeds;  ///< generated scenes
  /// A model of members (two or more): member m trains on the labelled segments and the scenes
  /// generated from member_seeds[m] alone; their log-odds are averaged (ensemble.h). Disjoint
  /// ranges; empty for one classifier.
  std::vector<std::pair<uint64_t, uint64_t>> member_seeds;
  int folds = 4;
  /// The classifier plugin's own training options (`affmap train --options`; a JSON object, "l2"
  /// included), checked by the plugin before any job starts.
  nlohmann::json options = nlohmann::json::object();
  std::string classifier = "classifier_logreg";  ///< the classifier plugin to train
  /// kScoredRows: the model's prior is that of the labelled scans when the generated scenes
  /// only train (prior_shift.h).
  PriorSource prior = PriorSource::kTrainingRows;
  bool activate = false;
};

/// The service.
class AffmapService {
 public:
  /// Opens the store in config.data_dir, loads plugins and the model, rebuilds the maps.
  static Result<std::unique_ptr<AffmapService>> Open(const ServiceConfig& config);
  /// Drains uploads and jobs, saves the octrees.
  ~AffmapService();

  /// Runs an upload on the worker pool and waits for it to be stored. kUnavailable when the
  /// queue is full or the service is draining.
  Result<UploadResult> Upload(UploadRequest request);

  Result<MapInfo> PutMap(const std::string& name, std::optional<double> resolution_m,
                         std::optional<double> max_range_m, bool* created);
  Result<MapInfo> GetMap(const std::string& name) const;
  std::vector<MapInfo> ListMaps() const;

  Result<std::vector<store::ScanRecord>> ListScans(const std::string& map, int limit, int offset,
                                                   int64_t* total) const;
  Result<store::ScanRecord> GetScan(const std::string& map, int64_t id) const;
  /// The segment id of every uploaded point (-1 none), and the scan's width and height.
  Result<store::ScanRecord> Segmentation(const std::string& map, int64_t id) const;
  /// The viewer's binary cloud (see docs/server-api.md), at most max_points (0: all).
  Result<std::string> CloudBinary(const std::string& map, int64_t id, size_t max_points) const;
  Status DeleteScan(const std::string& map, int64_t id);

  Result<std::vector<SegmentSummary>> Segments(const std::string& map, const SegmentFilter& filter,
                                               int64_t* total) const;
  Result<SegmentDetail> Segment(const std::string& map, int64_t id) const;
  /// Labels a segment, or its whole object; returns the ids labelled.
  Result<std::vector<int64_t>> PutLabels(const std::string& map, int64_t segment_id,
                                         const store::LabelRecord& labels, bool whole_object);

  Result<std::vector<CandidateAnswer>> Candidates(const std::string& map,
                                                  const CandidateQuery& query) const;
  Result<std::vector<ObjectSummary>> Objects(const std::string& map, int limit, int offset,
                                             int64_t* total) const;
  Result<ObjectSummary> Object(const std::string& map, int64_t id) const;
  /// The Algorithm 1 tree over the map's segments (the API's JSON), with the given split rule,
  /// depth limit and smallest node that is split (the entropy form is the service's).
  Result<nlohmann::json> Tree(const std::string& map, const KMeansTreeOptions& options) const;

  Result<std::string> OctomapBinary(const std::string& map) const;
  Result<OccupancyAnswer> Occupancy(const std::string& map, const Eigen::Vector3f& point) const;
  Result<std::vector<Eigen::Vector3f>> Voxels(const std::string& map, size_t max_voxels) const;
  /// The map's resolution.
  Result<double> Resolution(const std::string& map) const;

  Result<std::vector<store::ModelRecord>> ListModels() const;
  Result<store::ModelRecord> GetModel(int64_t id) const;
  /// Queues a training job; returns its id.
  Result<int64_t> StartTraining(TrainRequest request);
  Result<store::JobRecord> GetJob(int64_t id) const;
  /// Makes a stored model active and re-scores every stored segment; returns their count.
  Result<size_t> ActivateModel(int64_t id);
  int64_t ActiveModelId() const;
  /// The settings in which the pipeline a model was trained under differs from this server's
  /// (PipelineDifferences); empty when they agree or the model file predates the record.
  std::vector<std::string> PipelineDifferencesOf(const ModelFile& model) const;

  const std::vector<PluginInfo>& Plugins() const { return plugins_->plugins(); }
  const std::vector<std::string>& FeatureNames() const;
  const std::vector<std::string>& Warnings() const { return runtime_->warnings(); }
  /// Uploads waiting or running.
  size_t QueueDepth() const { return uploads_->Depth(); }
  /// Stops taking uploads, finishes the accepted ones and the jobs, saves the octrees.
  void Drain();
  bool draining() const { return draining_; }
  /// Totals over all maps.
  size_t TotalSegments() const;
  size_t TotalScans() const;
  store::Store& store() { return *store_; }
  /// Pipeline stage times of the last uploads (for metrics): sum and count per stage.
  std::map<std::string, std::pair<double, int64_t>> StageTotals() const;

 private:
  AffmapService() = default;
  /// An octree snapshot is written after at least this many scans, and at least one scan per
  /// kOctreeNodesPerSnapshotScan nodes of tree (a snapshot holds 5 bytes per node), so that its
  /// cost per scan stays bounded as the map grows (a crash replays the scans since the last
  /// snapshot).
  static constexpr int kMinScansPerOctreeSnapshot = 20;
  static constexpr size_t kOctreeNodesPerSnapshotScan = 100'000;
  Status LoadInitialModel();
  /// Logs each setting of the pipeline the model (named by what) was trained under that differs
  /// from this server's.
  void LogPipelineDifferences(const std::string& what, const ModelFile& model) const;
  Status LoadMaps();
  Result<std::shared_ptr<MapState>> MapOrError(const std::string& map) const;
  Result<std::shared_ptr<MapState>> EnsureMapState(const std::string& name);
  /// Runs one upload up to its durable store and merge; `after` gets the octree insertion to
  /// run once the upload is answered.
  Result<UploadResult> Ingest(const UploadRequest& request, std::function<void()>* after);
  void InsertIntoOctree(MapState& state, int64_t scan_id,
                        const std::vector<Eigen::Vector3f>& points_map,
                        const Eigen::Vector3f& origin_map);
  /// Stores the octree snapshot; hold state.octree_mutex.
  void SaveOctreeLocked(MapState& state);
  /// Adds a stored scan's segments to the merger (built first when missing); hold merge_mutex.
  Status MergeScan(MapState& state, int64_t scan_id, std::vector<ViewSegment> segments);
  /// Builds the merger from every stored scan but skip_scan_id; hold merge_mutex.
  Status RebuildMerger(MapState& state, int64_t skip_scan_id);
  /// Replays stored scans after after_scan_id into the octree (0: a fresh octree).
  Status RebuildOctree(MapState& state, int64_t after_scan_id);
  /// The merger's objects into the store and the read model; hold merge_mutex.
  Status PublishObjects(MapState& state);
  /// After the merger added scan_id: only the objects holding its segments into the store and
  /// the read model, and the objects they absorbed out of both (no object is re-summarised or
  /// compared but those); hold merge_mutex.
  Status PublishObjectsOfScan(MapState& state, int64_t scan_id);
  /// Objects (their probabilities from their members') into the read model, and into the
  /// store those whose members changed (all of them with rewrite_all); hold merge_mutex.
  Status StoreObjects(MapState& state, std::vector<store::ObjectRecord> records, bool rewrite_all);
  /// The objects' probabilities again after their segments were re-scored.
  Status RescoreObjects(MapState& state);
  /// The model's scores of the stored segments whose id is above after_id (those of another
  /// feature layout left out) and their scans; last_read_id gets the highest id read (after_id
  /// when none).
  Result<store::Rescore> ScoreStoredSegments(const AffordanceModel& model, int64_t after_id,
                                             int64_t* last_read_id) const;
  void RunTraining(int64_t job_id, TrainRequest request);
  /// Appends the rows of the request's generated scenes: synthetic_seeds' (train-only when the
  /// num_scans labelled scans number at least the folds, scored otherwise), and each member's of
  /// member_seeds as its own train-only rows (an error with fewer scans than folds).
  Status AppendGeneratedScenes(store::JobRecord& job, const TrainRequest& request, int num_scans,
                               internal::TrainingRows* rows);
  /// The labelled rows of the scenes generated from seeds (first, last) in folder, which is
  /// removed afterwards. The job's progress goes from progress_start ("generating <what>") to
  /// half way to progress_end ("segmenting <what>").
  Result<LabelledRows> GeneratedSceneRows(store::JobRecord& job,
                                          std::pair<uint64_t, uint64_t> seeds,
                                          const std::filesystem::path& folder,
                                          const std::string& what, double progress_start,
                                          double progress_end);
  /// Cross-validates (when the scored groups number at least the folds) and trains the request's
  /// classifier, or its members, on rows: the model file, Table II in its metrics.
  Result<ModelFile> TrainModelFile(store::JobRecord& job, const TrainRequest& request,
                                   const internal::TrainingRows& rows);
  void UpdateJob(store::JobRecord& job, const std::string& state, double progress,
                 const std::string& message);

  ServiceConfig config_;
  std::unique_ptr<store::Store> store_;
  std::unique_ptr<PluginHost> plugins_;
  std::unique_ptr<PipelineRuntime> runtime_;
  MapRegistry maps_;
  std::unique_ptr<WorkerPool> uploads_;
  std::unique_ptr<WorkerPool> jobs_;
  std::atomic<bool> draining_{false};
  mutable std::mutex stage_mutex_;
  std::mutex activation_mutex_;  ///< one ActivateModel at a time
  ModelSwapGate swap_gate_;      ///< uploads against the active model's swap
  std::map<std::string, std::pair<double, int64_t>> stage_totals_;
};

}  // namespace affmap
