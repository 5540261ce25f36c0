// Opening the service: store, plugins, pipeline, model and the maps' live state.
#include "service/affmap_service.h"

#include <cstdio>
#include <filesystem>

#include "service/service_internal.h"
#include "store/clock.h"

namespace affmap {

Result<std::unique_ptr<AffmapService>> AffmapService::Open(const ServiceConfig& config) {
  std::unique_ptr<AffmapService> service(new AffmapService());
  service->config_ = config;
  std::error_code error;
  std::filesystem::create_directories(config.data_dir, error);
  if (error) {
    return Status(ErrorCode::kIo,
                  "cannot create data folder " + config.data_dir + ": " + error.message());
  }
  store::StoreConfig store_config;
  store_config.path = (std::filesystem::path(config.data_dir) / "affmap.db").string();
  auto opened = store::Store::Open(store_config);
  if (!opened.ok()) return opened.status();
  service->store_ = std::move(opened).value();
  service->plugins_ = PluginHost::LoadFolders(config.plugin_dirs);
  auto runtime = PipelineRuntime::Create(config, *service->plugins_);
  if (!runtime.ok()) return runtime.status();
  service->runtime_ = std::move(runtime).value();
  if (Status model = service->LoadInitialModel(); !model.ok()) return model;
  if (Status failed = service->store_->FailUnfinishedJobs(store::NowRfc3339()); !failed.ok()) {
    return failed;
  }
  if (Status maps = service->LoadMaps(); !maps.ok()) return maps;
  service->uploads_ = std::make_unique<WorkerPool>(config.upload_workers, config.upload_queue);
  service->jobs_ = std::make_unique<WorkerPool>(1, 16);
  return service;
}

AffmapService::~AffmapService() { Drain(); }

void AffmapService::Drain() {
  draining_ = true;
  if (uploads_) uploads_->Drain();
  if (jobs_) jobs_->Drain();
  for (const auto& state : maps_.All()) {
    std::lock_guard lock(state->octree_mutex);
    if (state->scans_since_octree_save > 0) SaveOctreeLocked(*state);
  }
  if (store_) (void)store_->Checkpoint();
}

/// The model to start with: the stored active one, else the configured one (the embedded
/// default or a file), which is then stored and made active.
Status AffmapService::LoadInitialModel() {
  if (auto active_id = store_->ActiveModelId(); active_id.ok()) {
    auto record = store_->GetModel(*active_id);
    if (!record.ok()) return record.status();
    auto file = ParseModelFile(record->model_json);
    if (!file.ok()) return file.status();
    auto model = runtime_->LoadModel(*file);
    if (model.ok()) {
      LogPipelineDifferences("stored active model " + std::to_string(*active_id), *file);
      runtime_->Activate(*active_id, std::move(model).value());
      return Status::Ok();
    }
    std::fprintf(stderr, "affmapd: stored active model %lld does not load (%s); using %s\n",
                 static_cast<long long>(*active_id), model.status().ToString().c_str(),
                 config_.model.c_str());
  }
  const bool embedded = config_.model == "embedded";
  auto file = embedded ? EmbeddedDefaultModel() : LoadModelFile(config_.model);
  if (!file.ok()) return file.status();
  auto model = runtime_->LoadModel(*file);
  if (!model.ok()) {
    return Status(model.status().code(),
                  "model " + config_.model + ": " + model.status().message());
  }
  LogPipelineDifferences("model " + config_.model, *file);
  store::ModelRecord record;
  record.name =
      embedded ? "embedded default" : std::filesystem::path(config_.model).filename().string();
  record.source = embedded ? "embedded" : "file";
  record.model_json = ModelFileToString(*file);
  if (file->metrics.contains("cross_validation")) {
    record.metrics_json = file->metrics["cross_validation"].dump();
  }
  record.created_at = store::NowRfc3339();
  auto id = store_->InsertModel(record);
  if (!id.ok()) return id.status();
  if (Status set = store_->SetActiveModel(*id); !set.ok()) return set;
  runtime_->Activate(*id, std::move(model).value());
  return Status::Ok();
}

Status AffmapService::LoadMaps() {
  auto maps = store_->ListMaps();
  if (!maps.ok()) return maps.status();
  for (const store::MapRecord& record : *maps) {
    auto state = internal::LoadMapState(*store_, record, config_);
    if (!state.ok())
      return Status(state.status().code(), "map " + record.name + ": " + state.status().message());
    std::shared_ptr<MapState> added = maps_.Add(std::move(state).value());
    if (Status octree = RebuildOctree(*added, added->octree_last_scan_id); !octree.ok()) {
      return octree;
    }
  }
  return Status::Ok();
}

Result<std::shared_ptr<MapState>> AffmapService::MapOrError(const std::string& map) const {
  auto state = maps_.Find(map);
  if (!state) return Status(ErrorCode::kNotFound, "map '" + map + "' not found");
  return state;
}

Result<std::shared_ptr<MapState>> AffmapService::EnsureMapState(const std::string& name) {
  if (auto state = maps_.Find(name)) return state;
  store::MapRecord record;
  record.name = name;
  record.resolution_m = config_.map.resolution_m;
  record.max_range_m = config_.map.max_range_m;
  record.created_at = store::NowRfc3339();
  auto stored = store_->EnsureMap(record);
  if (!stored.ok()) return stored.status();
  auto state = internal::LoadMapState(*store_, *stored, config_);
  if (!state.ok()) return state.status();
  (*state)->merger = std::make_unique<MultiViewMerger>(config_.merge);
  return maps_.Add(std::move(state).value());
}

MapInfo internal::DescribeMap(const store::Store& store, const MapState& state) {
  MapInfo info;
  info.record = state.record;
  int64_t total = 0;
  if (store.ListScans(state.record.name, 1, 0, &total).ok()) info.num_scans = total;
  info.num_segments = state.reads.NumSegments();
  info.num_objects = state.reads.NumObjects();
  info.octree_pending_scans = state.NumScansPendingOctree();
  return info;
}

Result<MapInfo> AffmapService::PutMap(const std::string& name, std::optional<double> resolution_m,
                                      std::optional<double> max_range_m, bool* created) {
  *created = false;
  if (auto existing = maps_.Find(name)) {
    const bool same = (!resolution_m || *resolution_m == existing->record.resolution_m) &&
                      (!max_range_m || *max_range_m == existing->record.max_range_m);
    if (!same) {
      return Status(ErrorCode::kConflict, "map '" + name + "' exists with resolution_m " +
                                              std::to_string(existing->record.resolution_m) +
                                              " and max_range_m " +
                                              std::to_string(existing->record.max_range_m));
    }
    return internal::DescribeMap(*store_, *existing);
  }
  store::MapRecord record;
  record.name = name;
  record.resolution_m = resolution_m.value_or(config_.map.resolution_m);
  record.max_range_m = max_range_m.value_or(config_.map.max_range_m);
  record.created_at = store::NowRfc3339();
  OccupancyMapConfig map_config = config_.map;
  map_config.resolution_m = record.resolution_m;
  map_config.max_range_m = record.max_range_m;
  if (Status valid = map_config.Validate(); !valid.ok()) return valid;
  auto stored = store_->EnsureMap(record);
  if (!stored.ok()) return stored.status();
  auto state = internal::LoadMapState(*store_, *stored, config_);
  if (!state.ok()) return state.status();
  (*state)->merger = std::make_unique<MultiViewMerger>(config_.merge);
  *created = true;
  return internal::DescribeMap(*store_, *maps_.Add(std::move(state).value()));
}

Result<MapInfo> AffmapService::GetMap(const std::string& name) const {
  auto state = MapOrError(name);
  if (!state.ok()) return state.status();
  return internal::DescribeMap(*store_, **state);
}

std::vector<MapInfo> AffmapService::ListMaps() const {
  std::vector<MapInfo> maps;
  for (const auto& state : maps_.All()) maps.push_back(internal::DescribeMap(*store_, *state));
  return maps;
}

const std::vector<std::string>& AffmapService::FeatureNames() const {
  return runtime_->extractor().feature_names();
}

size_t AffmapService::TotalSegments() const {
  size_t total = 0;
  for (const auto& state : maps_.All()) total += state->reads.NumSegments();
  return total;
}

size_t AffmapService::TotalScans() const {
  size_t total = 0;
  for (const auto& map : ListMaps()) total += map.num_scans;
  return total;
}

std::map<std::string, std::pair<double, int64_t>> AffmapService::StageTotals() const {
  std::lock_guard lock(stage_mutex_);
  return stage_totals_;
}

int64_t AffmapService::ActiveModelId() const {
  auto active = runtime_->Active();
  return active ? active->id : 0;
}

}  // namespace affmap
