// Models and training jobs: rows from labelled segments and generated scenes, Table II by
// grouped cross-validation, a model stored and optionally activated; activation re-scores.
#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "grouping/entropy.h"
#include "learning/classifier.h"
#include "learning/cross_validation.h"
#include "learning/ensemble.h"
#include "learning/metrics.h"
#include "learning/monotone_constraints.h"
#include "pipeline/labelled_rows.h"
#include "pipeline/pipeline_record.h"
#include "service/service_internal.h"
#include "store/clock.h"
#include "synth/generator.h"

namespace affmap {
namespace {

using internal::TrainingRows;

Eigen::MatrixXf ToMatrix(const std::vector<std::vector<float>>& rows, size_t cols) {
  Eigen::MatrixXf m(rows.size(), cols);
  for (size_t r = 0; r < rows.size(); ++r) {
    for (size_t c = 0; c < cols; ++c) m(r, c) = rows[r][c];
  }
  return m;
}

/// Appends the labelled segments of stored scans to rows, one cross-validation group per scan
/// numbered densely from 0 (a scan id need not fit an int, and a negative group would mean "train
/// only"). Segments of another feature width or without labels are left out. Returns the number of
/// scans.
int AppendLabelledScans(const std::vector<store::SegmentRecord>& labelled, size_t cols,
                        TrainingRows* rows) {
  std::map<int64_t, int> group_of_scan;
  for (const auto& segment : labelled) {
    if (segment.features.size() != cols || !segment.labels) continue;
    rows->features.push_back(segment.features);
    rows->truth.push_back(segment.labels->labels);
    const int next_group = static_cast<int>(group_of_scan.size());
    rows->group.push_back(group_of_scan.try_emplace(segment.scan_id, next_group).first->second);
  }
  rows->sources.push_back(std::to_string(rows->truth.size()) + " labelled segments");
  return static_cast<int>(group_of_scan.size());
}

/// Appends generated scenes' rows of cols features to rows: all in train_only_group when given,
/// else each in its scene's group after the first group_offset groups. An error when their
/// width is not cols.
Status AppendSceneRows(const LabelledRows& scene_rows, size_t cols,
                       std::optional<int> train_only_group, int group_offset, TrainingRows* rows) {
  if (static_cast<size_t>(scene_rows.features.cols()) != cols) {
    return Status(ErrorCode::kInternal, "generated scenes of " +
                                            std::to_string(scene_rows.features.cols()) +
                                            " features, not " + std::to_string(cols));
  }
  for (Eigen::Index r = 0; r < scene_rows.features.rows(); ++r) {
    std::vector<float> row(cols);
    for (size_t c = 0; c < cols; ++c) row[c] = scene_rows.features(r, static_cast<Eigen::Index>(c));
    rows->features.push_back(std::move(row));
    rows->truth.push_back(scene_rows.truth[r]);
    rows->group.push_back(train_only_group ? *train_only_group
                                           : group_offset + scene_rows.group[r]);
  }
  rows->sources.push_back(std::to_string(scene_rows.truth.size()) + " segments of " +
                          std::to_string(scene_rows.scene_names.size()) + " generated scenes");
  return Status::Ok();
}

/// A folder removed (with what it holds) when this goes out of scope.
struct RemovedOnExit {
  std::filesystem::path folder;
  ~RemovedOnExit() {
    std::error_code ignored;
    std::filesystem::remove_all(folder, ignored);
  }
};

/// "first-last", or "first" for one seed.
std::string SeedRangeText(std::pair<uint64_t, uint64_t> seeds) {
  return seeds.first == seeds.second
             ? std::to_string(seeds.first)
             : std::to_string(seeds.first) + "-" + std::to_string(seeds.second);
}

/// The seed ranges as their texts.
std::vector<std::string> SeedRangeTexts(const std::vector<std::pair<uint64_t, uint64_t>>& ranges) {
  std::vector<std::string> texts;
  for (const auto& range : ranges) texts.push_back(SeedRangeText(range));
  return texts;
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
  if (request.synthetic_seeds && !request.member_seeds.empty()) {
    return Status(ErrorCode::kInvalidValue,
                  "give synthetic_seeds (one model) or member_seeds (one member per range), "
                  "not both");
  }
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
                                   {"synthetic_seeds",
                                    request.synthetic_seeds
                                        ? nlohmann::json(SeedRangeText(*request.synthetic_seeds))
                                        : nlohmann::json(nullptr)},
                                   {"member_seeds", SeedRangeTexts(request.member_seeds)},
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
  TrainingRows rows;
  int num_scans = 0;
  if (request.use_labelled) {
    auto labelled = store_->LabelledSegments(request.maps);
    if (!labelled.ok()) return fail(labelled.status());
    num_scans = AppendLabelledScans(*labelled, FeatureNames().size(), &rows);
  }
  if (Status generated = AppendGeneratedScenes(job, request, num_scans, &rows); !generated.ok()) {
    return fail(generated);
  }
  if (rows.truth.size() < 10) {
    return fail(Status(ErrorCode::kInvalidValue,
                       "only " + std::to_string(rows.truth.size()) +
                           " labelled segments: at least 10 are needed to train"));
  }
  auto file = TrainModelFile(job, request, rows);
  if (!file.ok()) return fail(file.status());
  store::ModelRecord record;
  record.name = request.name.empty() ? "model of job " + std::to_string(job_id) : request.name;
  record.source = "trained";
  record.model_json = ModelFileToString(*file);
  const nlohmann::json table2 = file->metrics.value("cross_validation", nlohmann::json(nullptr));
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
      request.prior == PriorSource::kScoredRows && file->log_odds_offsets == LogOddsOffsets{};
  UpdateJob(
      job, "succeeded", 1.0,
      "trained on " + std::to_string(rows.truth.size()) + " segments" +
          (file->members.empty() ? "" : ", " + std::to_string(file->members.size()) + " members") +
          (unshifted ? "; prior \"scored\": every row was scored, no shift" : ""));
}

Status AffmapService::AppendGeneratedScenes(store::JobRecord& job, const TrainRequest& request,
                                            int num_scans, TrainingRows* rows) {
  const auto job_folder = std::filesystem::path(config_.data_dir) / "jobs" / std::to_string(job.id);
  const RemovedOnExit removed_on_exit{job_folder};
  const size_t cols = FeatureNames().size();
  if (request.synthetic_seeds) {
    auto scene_rows = GeneratedSceneRows(job, *request.synthetic_seeds, job_folder / "scenes",
                                         "scenes", 0.1, 0.5);
    if (!scene_rows.ok()) return scene_rows.status();
    // With enough labelled scans to cross-validate, the generated scenes train every fold and
    // Table II scores the site's own scans; otherwise the scenes are scored too.
    const bool train_only = num_scans >= request.folds;
    return AppendSceneRows(*scene_rows, cols,
                           train_only ? std::optional<int>(kTrainOnlyGroup) : std::nullopt,
                           num_scans, rows);
  }
  if (!request.member_seeds.empty() && num_scans < request.folds) {
    return Status(ErrorCode::kInvalidValue,
                  "member_seeds: each member's generated scenes train only, which needs at least "
                  "as many labelled scans as folds (" +
                      std::to_string(num_scans) + " scans, " + std::to_string(request.folds) +
                      " folds)");
  }
  const int num_members = static_cast<int>(request.member_seeds.size());
  for (int member = 0; member < num_members; ++member) {
    const auto& seeds = request.member_seeds[member];
    const std::string what =
        "scenes " + SeedRangeText(seeds) + " (" + MemberName(member, num_members) + ")";
    auto scene_rows = GeneratedSceneRows(
        job, seeds, job_folder / ("member_" + std::to_string(member)), what,
        0.1 + 0.5 * member / num_members, 0.1 + 0.5 * (member + 1) / num_members);
    if (!scene_rows.ok()) return scene_rows.status();
    if (Status added =
            AppendSceneRows(*scene_rows, cols, TrainOnlyGroupOfMember(member), num_scans, rows);
        !added.ok()) {
      return added;
    }
  }
  return Status::Ok();
}

Result<LabelledRows> AffmapService::GeneratedSceneRows(store::JobRecord& job,
                                                       std::pair<uint64_t, uint64_t> seeds,
                                                       const std::filesystem::path& folder,
                                                       const std::string& what,
                                                       double progress_start, double progress_end) {
  synth::SynthOptions synth;
  synth.out_dir = folder;
  synth.first_seed = seeds.first;
  synth.last_seed = seeds.second;
  synth.profile = runtime_->Active()->model.file().robot_profile;
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);  // nothing left from an earlier run
  Result<LabelledRows> scene_rows = [&]() -> Result<LabelledRows> {
    std::ostringstream progress;
    UpdateJob(job, "running", progress_start, "generating " + what);
    if (Status generated = synth::GenerateScenes(synth, progress); !generated.ok()) {
      return generated;
    }
    auto folders = FindSceneFolders({folder});
    if (!folders.ok()) return folders.status();
    UpdateJob(job, "running", (progress_start + progress_end) / 2, "segmenting generated " + what);
    return BuildLabelledRows(*folders, runtime_->extractor(), runtime_->options().pipeline,
                             progress);
  }();
  std::filesystem::remove_all(folder, ignored);
  return scene_rows;
}

Result<ModelFile> AffmapService::TrainModelFile(store::JobRecord& job, const TrainRequest& request,
                                                const TrainingRows& rows) {
  const Eigen::MatrixXf features = ToMatrix(rows.features, FeatureNames().size());
  const affmap_plugin_descriptor* descriptor = runtime_->Classifier(request.classifier);
  const int num_members = std::max<int>(1, static_cast<int>(request.member_seeds.size()));
  nlohmann::json metrics = nlohmann::json::object();
  std::set<int> groups;  // the scored groups; train-only rows (negative) are none
  for (int group : rows.group) {
    if (group >= 0) groups.insert(group);
  }
  if (request.folds >= 2 && static_cast<int>(groups.size()) >= request.folds) {
    UpdateJob(job, "running", 0.6, "cross-validating");
    auto cv = CrossValidate(features, rows.truth, rows.group, request.folds, descriptor,
                            request.options, request.prior, num_members);
    if (!cv.ok()) return cv.status();
    metrics = {{"cross_validation", Table2ToJson(cv->table)}, {"folds", request.folds}};
  }
  UpdateJob(job, "running", 0.85, "training the final model");
  auto trained = TrainMembersOnEveryRow(features, rows.truth, rows.group, num_members, descriptor,
                                        request.options, request.prior);
  if (!trained.ok()) return trained.status();
  ModelFile file =
      TrainedModelFile(*trained, {FeatureNames(), runtime_->Active()->model.file().robot_profile,
                                  rows.sources, rows.truth.size(), runtime_->pipeline_record()});
  file.metrics = std::move(metrics);
  return file;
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
