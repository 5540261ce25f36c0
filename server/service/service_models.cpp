// Models and training jobs: rows from labelled segments and generated scenes, Table II by
// grouped cross-validation, a model stored and optionally activated; activation re-scores.
#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "grouping/entropy.h"
#include "learning/classifier.h"
#include "learning/cross_validation.h"
#include "learning/metrics.h"
#include "learning/monotone_constraints.h"
#include "pipeline/labelled_rows.h"
#include "pipeline/pipeline_record.h"
#include "service/service_internal.h"
#include "store/clock.h"
#include "synth/generator.h"

namespace affmap {
namespace {

/// Feature rows with their truth and groups, from any source.
struct TrainingRows {
  std::vector<std::vector<float>> features;
  std::vector<LabelTruth> truth;
  std::vector<int> group;
  std::vector<std::string> sources;
};

Eigen::MatrixXf ToMatrix(const std::vector<std::vector<float>>& rows, size_t cols) {
  Eigen::MatrixXf m(rows.size(), cols);
  for (size_t r = 0; r < rows.size(); ++r) {
    for (size_t c = 0; c < cols; ++c) m(r, c) = rows[r][c];
  }
  return m;
}

/// Ok when the classifier plugin accepts options; its refusal otherwise. Only the plugin knows
/// its keys and ranges, so it trains once on two rows of cols features (all 0 and every label
/// negative, then all 1 and positive): a bad option is refused before any job is queued, not
/// when the job gets to it.
Status CheckTrainingOptions(const affmap_plugin_descriptor* descriptor,
                            const nlohmann::json& options, size_t cols) {
  auto classifier = Classifier::Create(descriptor);
  if (!classifier.ok()) return classifier.status();
  LabelTruth positive{};
  positive.fill(true);
  std::vector<float> features(2 * cols, 0.f);
  std::fill(features.begin() + static_cast<std::ptrdiff_t>(cols), features.end(), 1.f);
  return classifier->Train(features, cols, {LabelTruth{}, positive}, options);
}

}  // namespace

Result<std::vector<store::ModelRecord>> AffmapService::ListModels() const {
  return store_->ListModels();
}

Result<store::ModelRecord> AffmapService::GetModel(int64_t id) const {
  return store_->GetModel(id);
}

Result<store::JobRecord> AffmapService::GetJob(int64_t id) const { return store_->GetJob(id); }

std::vector<std::string> AffmapService::PipelineDifferencesOf(const ModelFile& model) const {
  return PipelineDifferences(model, runtime_->pipeline_record());
}

void AffmapService::LogPipelineDifferences(const std::string& what, const ModelFile& model) const {
  for (const std::string& line : PipelineDifferencesOf(model)) {
    std::fprintf(stderr, "affmapd: warning: %s was trained under another pipeline: %s\n",
                 what.c_str(), line.c_str());
  }
}

Result<int64_t> AffmapService::StartTraining(TrainRequest request) {
  if (draining_) return Status(ErrorCode::kUnavailable, "the server is shutting down");
  for (const std::string& map : request.maps) {
    if (auto state = MapOrError(map); !state.ok()) return state.status();
  }
  if (runtime_->Classifier(request.classifier) == nullptr) {
    return Status(ErrorCode::kInvalidValue,
                  "no classifier plugin named '" + request.classifier +
                      "' (classifier_logreg and classifier_gbt are built in)");
  }
  auto resolved = ResolveTrainingOptions(request.classifier, request.options, FeatureNames());
  if (!resolved.ok()) return resolved.status();
  request.options = *resolved;
  if (Status fits = CheckPriorSourceFits(request.prior, request.options); !fits.ok()) return fits;
  // Options sized by the features are checked on rows of the real width, others on one column
  // (a cheaper trial fit).
  const size_t trial_cols = request.options.contains("monotone") ? FeatureNames().size() : 1;
  if (Status checked = CheckTrainingOptions(runtime_->Classifier(request.classifier),
                                            request.options, trial_cols);
      !checked.ok()) {
    return checked;
  }
  store::JobRecord job;
  job.kind = "train";
  job.state = "queued";
  job.message = "waiting for the training worker";
  job.params_json = nlohmann::json{{"name", request.name},
                                   {"maps", request.maps},
                                   {"folds", request.folds},
                                   {"options", request.options},
                                   {"classifier", request.classifier},
                                   {"prior", PriorSourceName(request.prior)},
                                   {"activate", request.activate}}
                        .dump();
  job.created_at = job.updated_at = store::NowRfc3339();
  auto id = store_->InsertJob(job);
  if (!id.ok()) return id.status();
  const int64_t job_id = *id;
  if (!jobs_->TrySubmit([this, job_id, request] { RunTraining(job_id, request); })) {
    job.id = job_id;
    UpdateJob(job, "failed", 0, "too many training jobs queued");
    return Status(ErrorCode::kUnavailable, "too many training jobs queued");
  }
  return job_id;
}

void AffmapService::UpdateJob(store::JobRecord& job, const std::string& state, double progress,
                              const std::string& message) {
  job.state = state;
  job.progress = progress;
  job.message = message;
  job.updated_at = store::NowRfc3339();
  if (Status updated = store_->UpdateJob(job); !updated.ok()) {
    std::fprintf(stderr, "affmapd: job %lld: %s\n", static_cast<long long>(job.id),
                 updated.ToString().c_str());
  }
}

void AffmapService::RunTraining(int64_t job_id, TrainRequest request) {
  auto loaded = store_->GetJob(job_id);
  if (!loaded.ok()) return;
  store::JobRecord job = *loaded;
  auto fail = [&](const Status& status) {
    job.error_json =
        nlohmann::json{{"code", ErrorCodeName(status.code())}, {"message", status.message()}}
            .dump();
    UpdateJob(job, "failed", job.progress, status.message());
  };
  UpdateJob(job, "running", 0.05, "gathering labelled segments");
  const size_t cols = FeatureNames().size();
  TrainingRows rows;
  // Cross-validation groups: one per scan, numbered densely (a scan id need not fit an int, and
  // a negative group would mean "train only"), then one per generated scene.
  std::map<int64_t, int> group_of_scan;
  if (request.use_labelled) {
    auto labelled = store_->LabelledSegments(request.maps);
    if (!labelled.ok()) return fail(labelled.status());
    for (const auto& s : *labelled) {
      if (s.features.size() != cols || !s.labels) continue;
      rows.features.push_back(s.features);
      rows.truth.push_back(s.labels->labels);
      const int next_group = static_cast<int>(group_of_scan.size());
      rows.group.push_back(group_of_scan.try_emplace(s.scan_id, next_group).first->second);
    }
    rows.sources.push_back(std::to_string(rows.truth.size()) + " labelled segments");
  }
  if (request.synthetic_seeds) {
    UpdateJob(job, "running", 0.1, "generating scenes");
    const auto folder = std::filesystem::path(config_.data_dir) / "jobs" / std::to_string(job_id);
    synth::SynthOptions synth;
    synth.out_dir = folder;
    synth.first_seed = request.synthetic_seeds->first;
    synth.last_seed = request.synthetic_seeds->second;
    synth.profile = runtime_->Active()->model.file().robot_profile;
    std::ostringstream progress;
    if (Status generated = synth::GenerateScenes(synth, progress); !generated.ok())
      return fail(generated);
    UpdateJob(job, "running", 0.3, "segmenting generated scenes");
    auto folders = FindSceneFolders({folder});
    if (!folders.ok()) return fail(folders.status());
    auto scene_rows =
        BuildLabelledRows(*folders, runtime_->extractor(), runtime_->options().pipeline, progress);
    std::error_code ignored;
    std::filesystem::remove_all(folder, ignored);
    if (!scene_rows.ok()) return fail(scene_rows.status());
    // With enough labelled scans to cross-validate, the generated scenes train every fold and
    // Table II scores the site's own scans; otherwise the scenes are scored too.
    const bool scenes_train_only = static_cast<int>(group_of_scan.size()) >= request.folds;
    const int group_offset = static_cast<int>(group_of_scan.size());  // after the scans'
    for (Eigen::Index r = 0; r < scene_rows->features.rows(); ++r) {
      std::vector<float> row(cols);
      for (size_t c = 0; c < cols; ++c) row[c] = scene_rows->features(r, c);
      rows.features.push_back(std::move(row));
      rows.truth.push_back(scene_rows->truth[r]);
      rows.group.push_back(scenes_train_only ? kTrainOnlyGroup
                                             : group_offset + scene_rows->group[r]);
    }
    rows.sources.push_back(std::to_string(scene_rows->truth.size()) + " segments of " +
                           std::to_string(scene_rows->scene_names.size()) + " generated scenes");
  }
  if (rows.truth.size() < 10) {
    return fail(Status(ErrorCode::kInvalidValue,
                       "only " + std::to_string(rows.truth.size()) +
                           " labelled segments: at least 10 are needed to train"));
  }
  const Eigen::MatrixXf features = ToMatrix(rows.features, cols);
  const nlohmann::json& options = request.options;
  nlohmann::json table2 = nullptr;
  std::set<int> groups(rows.group.begin(), rows.group.end());
  groups.erase(kTrainOnlyGroup);  // train-only rows are no cross-validation group
  if (request.folds >= 2 && static_cast<int>(groups.size()) >= request.folds) {
    UpdateJob(job, "running", 0.6, "cross-validating");
    auto cv = CrossValidate(features, rows.truth, rows.group, request.folds,
                            runtime_->Classifier(request.classifier), options, request.prior);
    if (!cv.ok()) return fail(cv.status());
    table2 = Table2ToJson(cv->table);
  }
  UpdateJob(job, "running", 0.85, "training the final model");
  auto classifier = Classifier::Create(runtime_->Classifier(request.classifier));
  if (!classifier.ok()) return fail(classifier.status());
  if (Status trained = classifier->Train(features, rows.truth, options); !trained.ok()) {
    return fail(trained);
  }
  ModelFile file;
  file.classifier_name = classifier->name();
  file.classifier_version = classifier->version();
  file.feature_names = FeatureNames();
  file.robot_profile = runtime_->Active()->model.file().robot_profile;
  file.training.scenes = rows.sources;
  file.training.segments = rows.truth.size();
  file.training.created_at = CurrentUtcTimestamp();
  file.parameters = classifier->parameters();
  file.pipeline = runtime_->pipeline_record();
  file.log_odds_offsets = PriorOffsets(request.prior, rows.truth, rows.group);
  if (!table2.is_null()) file.metrics = {{"cross_validation", table2}, {"folds", request.folds}};
  store::ModelRecord record;
  record.name = request.name.empty() ? "model of job " + std::to_string(job_id) : request.name;
  record.source = "trained";
  record.model_json = ModelFileToString(file);
  record.metrics_json = table2.is_null() ? "" : table2.dump();
  record.created_at = store::NowRfc3339();
  auto model_id = store_->InsertModel(record);
  if (!model_id.ok()) return fail(model_id.status());
  if (request.activate) {
    UpdateJob(job, "running", 0.95, "activating and re-scoring");
    if (auto activated = ActivateModel(*model_id); !activated.ok()) return fail(activated.status());
  }
  job.result_json = nlohmann::json{{"model_id", *model_id}, {"table2", table2}}.dump();
  const bool unshifted =
      request.prior == PriorSource::kScoredRows && file.log_odds_offsets == LogOddsOffsets{};
  UpdateJob(job, "succeeded", 1.0,
            "trained on " + std::to_string(rows.truth.size()) + " segments" +
                (unshifted ? "; prior \"scored\": every row was scored, no shift" : ""));
}

Result<store::Rescore> AffmapService::ScoreStoredSegments(const AffordanceModel& model,
                                                          int64_t after_id,
                                                          int64_t* last_read_id) const {
  auto stored = store_->SegmentFeatures(after_id);
  if (!stored.ok()) return stored.status();
  *last_read_id = stored->empty() ? after_id : stored->back().id;
  const size_t cols = FeatureNames().size();
  std::vector<std::vector<float>> feature_rows;
  store::Rescore rescore;
  std::set<int64_t> scans;
  for (auto& s : *stored) {
    if (s.features.size() != cols) continue;  // stored under another feature layout
    feature_rows.push_back(std::move(s.features));
    rescore.scores.push_back({s.id, {}, 0});
    scans.insert(s.scan_id);
  }
  rescore.scan_ids.assign(scans.begin(), scans.end());
  if (rescore.scores.empty()) return rescore;
  auto probabilities = model.Predict(ToMatrix(feature_rows, cols));
  if (!probabilities.ok()) return probabilities.status();
  for (size_t i = 0; i < rescore.scores.size(); ++i) {
    rescore.scores[i].probabilities = (*probabilities)[i];
    rescore.scores[i].entropy = LabelEntropy((*probabilities)[i], config_.entropy_form);
  }
  return rescore;
}

Result<size_t> AffmapService::ActivateModel(int64_t id) {
  std::lock_guard activation(activation_mutex_);  // one activation at a time
  auto record = store_->GetModel(id);
  if (!record.ok()) return record.status();
  auto file = ParseModelFile(record->model_json);
  if (!file.ok()) return file.status();
  auto model = runtime_->LoadModel(*file);
  if (!model.ok()) {
    return Status(
        ErrorCode::kConflict,
        "model " + std::to_string(id) + " does not fit this pipeline: " + model.status().message());
  }
  LogPipelineDifferences("model " + std::to_string(id), *file);
  // Most segments are scored while uploads go on; those stored meanwhile once the gate holds
  // uploads back, so that none keeps the old model's scores.
  int64_t last_read_id = 0;
  auto rescore = ScoreStoredSegments(*model, 0, &last_read_id);
  if (!rescore.ok()) return rescore.status();
  ModelSwapGate::Swap swap(swap_gate_);
  auto late = ScoreStoredSegments(*model, last_read_id, &last_read_id);
  if (!late.ok()) return late.status();
  rescore->model_id = id;
  rescore->scores.insert(rescore->scores.end(), late->scores.begin(), late->scores.end());
  rescore->scan_ids.insert(rescore->scan_ids.end(), late->scan_ids.begin(), late->scan_ids.end());
  auto written = store_->ActivateRescored(*rescore);
  if (!written.ok()) return written.status();
  // The store names the model active now: uploads use it even if an object summary fails.
  for (const auto& state : maps_.All()) state->reads.SetScores(rescore->scores);
  runtime_->Activate(id, std::move(model).value());
  for (const auto& state : maps_.All()) {
    if (Status objects = RescoreObjects(*state); !objects.ok()) return objects;
  }
  return *written;
}

}  // namespace affmap
