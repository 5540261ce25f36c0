// `affmap train --scenes DIR... --out MODEL [--folds K] [--also-train DIR...] [--classifier NAME]
// [--l2 L] [--options JSON] [--prior P] [--rows-csv FILE] [--config FILE]
// [--model-per-also-train]`: Table II from k-fold cross-validation grouped by scene, then a model
// trained on every scene, and how closely the scored segments follow the objects.
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>

#include "app/cli/pipeline_setup.h"
#include "learning/classifier.h"
#include "learning/cross_validation.h"
#include "learning/ensemble.h"
#include "learning/model_file.h"
#include "learning/monotone_constraints.h"
#include "learning/prior_shift.h"
#include "pipeline/pipeline_record.h"

namespace affmap::cli {
namespace {

std::string Usage() {
  return "affmap train --scenes DIR... --out MODEL [--folds K] [--also-train DIR...] "
         "[--classifier " +
         BuiltinClassifierNames("|") +
         "] [--l2 LAMBDA] [--options JSON] [--prior training|scored] [--rows-csv FILE] "
         "[--config FILE] [--model-per-also-train]\n"
         "  --also-train: scenes every fold trains on and none is scored on (generated scenes, "
         "say); the model trains on them too\n"
         "  --model-per-also-train: one model per --also-train DIR (two or more), each on the "
         "--scenes rows and that DIR's scenes; their log-odds are averaged\n"
         "  --l2: the weights' L2 penalty (logistic regression) or the leaf values' (boosted "
         "trees)\n"
         "  --options: the classifier's own training options, a JSON object (--l2 on top)\n"
         "  --prior: the label frequencies the model predicts with: of every training row "
         "(default) or of the --scenes rows alone (shifting the log-odds of the mix with "
         "--also-train)";
}

/// The classifier's training options: --options (a JSON object), then --l2 on top.
Result<nlohmann::json> TrainingOptions(const ParsedArgs& parsed) {
  nlohmann::json options = nlohmann::json::object();
  if (auto text = parsed.value("options")) {
    options = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
    if (!options.is_object()) {
      return Status(ErrorCode::kInvalidArgument, "--options must be a JSON object");
    }
  }
  if (auto text = parsed.value("l2")) {
    double l2 = 0;
    const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), l2);
    if (error != std::errc() || end != text->data() + text->size() || !(l2 >= 0)) {
      return Status(ErrorCode::kInvalidArgument, "--l2 must be a number >= 0, not '" + *text + "'");
    }
    options["l2"] = l2;
  }
  return options;
}

/// An error naming a scene folder given both to --scenes and to --also-train: its rows would be
/// scored by folds that trained on them.
Status CheckDisjoint(const std::vector<std::filesystem::path>& scored_folders,
                     const std::vector<std::filesystem::path>& train_folders) {
  std::set<std::filesystem::path> scored_set;
  for (const auto& folder : scored_folders) {
    scored_set.insert(std::filesystem::weakly_canonical(folder));
  }
  for (const auto& folder : train_folders) {
    if (scored_set.count(std::filesystem::weakly_canonical(folder))) {
      return Status(ErrorCode::kInvalidArgument,
                    folder.string() + " is in both --scenes and --also-train");
    }
  }
  return Status::Ok();
}

/// The scene folders under the roots of a flag (scene folders or folders of them).
Result<std::vector<std::filesystem::path>> SceneFoldersOf(const std::vector<std::string>& roots) {
  return FindSceneFolders({roots.begin(), roots.end()});
}

static_assert(kTrainOnlyGroup == TrainOnlyGroupOfMember(0), "one model's rows are member 0's");

/// The scene folders of each member's train-only rows: one member per --also-train root when
/// per_root, else one member of all of them (none without roots).
Result<std::vector<std::vector<std::filesystem::path>>> MemberFolders(
    const std::vector<std::string>& roots, bool per_root) {
  std::vector<std::vector<std::filesystem::path>> members;
  if (roots.empty()) return members;
  std::vector<std::vector<std::string>> roots_of_member;
  if (per_root) {
    for (const std::string& root : roots) roots_of_member.push_back({root});
  } else {
    roots_of_member.push_back(roots);
  }
  for (const auto& member_roots : roots_of_member) {
    auto folders = SceneFoldersOf(member_roots);
    if (!folders.ok()) return folders.status();
    members.push_back(std::move(*folders));
  }
  return members;
}

/// Appends the rows of member `member`'s scene folders as train-only rows of its own group. When
/// the member has a root of its own (own_root) and no labelled segments, that is an error naming
/// the root.
Status AppendMemberRows(const std::vector<std::filesystem::path>& folders, int member,
                        const std::optional<std::string>& own_root,
                        const FeatureExtractor& extractor, const PipelineConfig& config,
                        LabelledRows* rows) {
  auto extra = BuildLabelledRows(folders, extractor, config, std::cerr);
  if (!extra.ok()) return extra.status();
  if (own_root && extra->truth.empty()) {
    return Status(ErrorCode::kInvalidValue, "--also-train " + *own_root + ": no labelled segments");
  }
  return AppendLabelledRows(*rows, std::move(*extra), TrainOnlyGroupOfMember(member));
}

/// Writes one CSV line per scored row: origin, truth, out-of-fold probabilities, features.
Status WriteRowsCsv(const std::string& path, const LabelledRows& rows,
                    const std::vector<LabelProbabilities>& out_of_fold) {
  std::ofstream out(path);
  out << "scene,view,segment,object";
  for (auto name : kLabelNames) out << ",truth_" << name;
  for (auto name : kLabelNames) out << ",p_" << name;
  for (const auto& name : rows.feature_names) out << "," << name;
  out << "\n";
  for (size_t r = 0; r < rows.truth.size(); ++r) {
    if (rows.group[r] < 0) continue;  // train only: no out-of-fold output
    const RowOrigin& o = rows.origin[r];
    out << rows.scene_names[o.scene] << "," << o.view << "," << o.segment << "," << o.object_id;
    for (bool t : rows.truth[r]) out << "," << (t ? 1 : 0);
    for (float p : out_of_fold[r]) out << "," << p;
    for (Eigen::Index c = 0; c < rows.features.cols(); ++c) out << "," << rows.features(r, c);
    out << "\n";
  }
  return out ? Status::Ok() : Status(ErrorCode::kIo, "cannot write " + path);
}

}  // namespace

int RunTrain(const Args& args) {
  auto parsed =
      ParsedArgs::Parse(args, {"scenes", "out", "folds", "also-train", "classifier", "l2",
                               "options", "prior", "rows-csv", "config", "model-per-also-train"});
  if (!parsed.ok()) return UsageError("train", parsed.status().message(), Usage());
  const auto scenes = parsed->values("scenes");
  const auto out = parsed->value("out");
  auto folds = parsed->integer("folds", 4);
  if (scenes.empty() || !out)
    return UsageError("train", "--scenes and --out are required", Usage());
  if (!folds.ok()) return UsageError("train", folds.status().message(), Usage());
  auto options = TrainingOptions(*parsed);
  if (!options.ok()) return UsageError("train", options.status().message(), Usage());
  const auto prior = PriorSourceFromName(parsed->value("prior").value_or("training"));
  if (!prior.ok()) return UsageError("train", "--" + prior.status().message(), Usage());
  const std::string classifier_name =
      parsed->value("classifier").value_or(DefaultClassifierDescriptor()->name);
  const affmap_plugin_descriptor* descriptor = BuiltinClassifierDescriptor(classifier_name);
  if (descriptor == nullptr) {
    return UsageError("train", "unknown classifier '" + classifier_name + "'", Usage());
  }

  auto scored_folders = SceneFoldersOf(scenes);
  if (!scored_folders.ok()) return Failure("train", scored_folders.status());
  const std::vector<std::string> train_roots = parsed->values("also-train");
  const bool model_per_also_train = parsed->has("model-per-also-train");
  if (model_per_also_train && !parsed->values("model-per-also-train").empty()) {
    return UsageError("train", "--model-per-also-train takes no value", Usage());
  }
  if (model_per_also_train && train_roots.size() < 2) {
    return UsageError("train", "--model-per-also-train needs two or more --also-train folders",
                      Usage());
  }
  const int num_members = model_per_also_train ? static_cast<int>(train_roots.size()) : 1;
  auto member_folders = MemberFolders(train_roots, model_per_also_train);
  if (!member_folders.ok()) return Failure("train", member_folders.status());
  std::vector<std::filesystem::path> train_folders;
  for (const auto& folders : *member_folders) {
    train_folders.insert(train_folders.end(), folders.begin(), folders.end());
  }
  if (Status disjoint = CheckDisjoint(*scored_folders, train_folders); !disjoint.ok()) {
    return UsageError("train", disjoint.message(), Usage());
  }

  auto loaded_config = LoadPipelineConfig(*parsed);
  if (!loaded_config.ok()) return Failure("train", loaded_config.status());
  const PipelineConfig config = *loaded_config;
  auto extractor = BuiltinFeatureExtractor(config);
  if (!extractor.ok()) return Failure("train", extractor.status());
  options = ResolveTrainingOptions(classifier_name, *options, extractor->feature_names());
  if (!options.ok()) return UsageError("train", options.status().message(), Usage());
  if (Status fits = CheckPriorSourceFits(*prior, *options); !fits.ok()) {
    return UsageError("train", fits.message(), Usage());
  }
  auto rows = BuildLabelledRows(*scored_folders, *extractor, config, std::cerr);
  if (!rows.ok()) return Failure("train", rows.status());
  for (size_t member = 0; member < member_folders->size(); ++member) {
    const auto own_root =
        model_per_also_train ? std::optional<std::string>(train_roots[member]) : std::nullopt;
    if (Status added = AppendMemberRows((*member_folders)[member], static_cast<int>(member),
                                        own_root, *extractor, config, &*rows);
        !added.ok()) {
      return Failure("train", added);
    }
  }
  std::fprintf(stderr, "%zu segments from %zu scenes, %zu features\n", rows->truth.size(),
               rows->scene_names.size(), rows->feature_names.size());

  nlohmann::json metrics = nlohmann::json::object();
  if (*folds >= 2) {
    auto cv = CrossValidate(rows->features, rows->truth, rows->group, static_cast<int>(*folds),
                            descriptor, *options, *prior, num_members);
    if (!cv.ok()) return Failure("train", cv.status());
    std::printf("Table II: %lld-fold cross-validation by scene, %zu segments\n%s\n", *folds,
                cv->table.segments, FormatTable2(cv->table).c_str());
    metrics = {{"cross_validation", Table2ToJson(cv->table)}, {"folds", *folds}};
    if (auto csv = parsed->value("rows-csv")) {
      if (Status written = WriteRowsCsv(*csv, *rows, cv->out_of_fold); !written.ok()) {
        return Failure("train", written);
      }
    }
  }
  std::printf("%s\n", FormatSegmentationQuality(rows->segmentation).c_str());
  auto members = TrainMembersOnEveryRow(rows->features, rows->truth, rows->group, num_members,
                                        descriptor, *options, *prior);
  if (!members.ok()) return Failure("train", members.status());
  ModelFile model =
      TrainedModelFile(*members, {rows->feature_names, rows->profile, rows->scene_names,
                                  rows->truth.size(), PipelineRecord(config)});
  model.metrics = metrics;
  if (*prior == PriorSource::kScoredRows && train_folders.empty()) {
    std::fprintf(stderr, "--prior scored without --also-train: every row is scored, no shift\n");
  }
  if (Status saved = SaveModelFile(model, *out); !saved.ok()) return Failure("train", saved);
  std::fprintf(stderr, "model written to %s\n", out->c_str());
  return 0;
}

}  // namespace affmap::cli
