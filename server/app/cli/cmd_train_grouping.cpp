// `affmap train-grouping --scenes DIR... --out FILE`: fits the learned object grouping's pair
// model (boosted trees on the pair features of plugins/features_context/segment_pairs.h) on
// labelled scenes and writes it; models/grouping-model.json is this command's output on
// generated scenes (see the README).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/pipeline_setup.h"
#include "classifier_gbt/boosted_model.h"
#include "features_context/grouping_model.h"
#include "features_context/object_hypotheses.h"
#include "learning/model_file.h"
#include "pipeline/grouping_rows.h"

namespace affmap::cli {
namespace {

constexpr int kTrees = 200;
constexpr int kTreeDepth = 5;

/// Share of the rows where the 0/1 decisions equal same_object.
double Agreement(const Eigen::VectorXf& decisions, const std::vector<uint8_t>& same_object) {
  size_t agree = 0;
  for (size_t r = 0; r < same_object.size(); ++r) {
    agree += (decisions(static_cast<Eigen::Index>(r)) >= 0.5f) == (same_object[r] == 1);
  }
  return same_object.empty() ? 0.0 : static_cast<double>(agree) / same_object.size();
}

}  // namespace

int RunTrainGrouping(const Args& args) {
  const char* usage = "affmap train-grouping --scenes DIR... --out FILE [--config FILE]";
  auto parsed = ParsedArgs::Parse(args, {"scenes", "out", "config"});
  if (!parsed.ok()) return UsageError("train-grouping", parsed.status().message(), usage);
  const auto scenes = parsed->values("scenes");
  const auto out = parsed->value("out");
  if (scenes.empty() || !out) {
    return UsageError("train-grouping", "--scenes and --out are required", usage);
  }
  auto config = LoadPipelineConfig(*parsed);
  if (!config.ok()) return Failure("train-grouping", config.status());
  auto folders = FindSceneFolders({scenes.begin(), scenes.end()});
  if (!folders.ok()) return Failure("train-grouping", folders.status());
  auto rows = BuildGroupingRows(*folders, *config, std::cerr);
  if (!rows.ok()) return Failure("train-grouping", rows.status());
  if (rows->same_object.empty()) {
    return Failure("train-grouping",
                   Status(ErrorCode::kInvalidArgument, "the scenes give no pairs of segments"));
  }
  gbt::TargetMatrix targets(static_cast<Eigen::Index>(rows->same_object.size()), 1);
  for (size_t r = 0; r < rows->same_object.size(); ++r) {
    targets(static_cast<Eigen::Index>(r), 0) = rows->same_object[r];
  }
  gbt::BoostOptions options;
  options.num_trees = kTrees;
  options.tree.max_depth = kTreeDepth;
  const gbt::Model trees = gbt::TrainModel(rows->features, targets, options);

  const double model_agreement =
      Agreement(gbt::PredictProbabilities(trees, rows->features).col(0), rows->same_object);
  const auto& names = GroupingFeatureNames();
  const auto rules_join = std::find(names.begin(), names.end(), "rules_join") - names.begin();
  const double rules_agreement = Agreement(rows->features.col(rules_join), rows->same_object);
  std::printf(
      "%zu pairs of %zu views; one object: %.1f %%; the rules agree on %.1f %%, the "
      "model (on its training pairs) on %.1f %%\n",
      rows->same_object.size(), rows->views,
      100.0 * std::count(rows->same_object.begin(), rows->same_object.end(), 1) /
          rows->same_object.size(),
      100.0 * rules_agreement, 100.0 * model_agreement);
  const nlohmann::json training = {{"scenes", folders->size()},
                                   {"views", rows->views},
                                   {"pairs", rows->same_object.size()},
                                   {"created_at", CurrentUtcTimestamp()}};
  const nlohmann::json file = plugins::GroupingModelToJson(
      trees, plugins::kDefaultLinkThreshold, plugins::HypothesisConfig{}.pair_max_gap_m, training);
  std::ofstream stream(*out);
  stream << file.dump() << "\n";
  if (!stream) {
    return Failure("train-grouping", Status(ErrorCode::kIo, "cannot write " + *out));
  }
  std::fprintf(stderr, "grouping model written to %s\n", out->c_str());
  return 0;
}

}  // namespace affmap::cli
