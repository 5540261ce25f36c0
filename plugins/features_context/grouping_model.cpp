#include "grouping_model.h"

#include <nlohmann/json.hpp>
#include <string_view>

#include "classifier_gbt/gbt_model_json.h"
#include "segment_pairs.h"

namespace affmap::plugins {

extern const std::string_view kEmbeddedGroupingModelJson;

namespace {

bool Refuse(std::string* error, const std::string& message) {
  if (error != nullptr) *error = "grouping model: " + message;
  return false;
}

}  // namespace

bool GroupingModel::Load(const nlohmann::json& file, std::string* error) {
  const auto format = file.is_object() ? file.find("format") : file.end();
  if (!file.is_object() || format == file.end() || *format != kGroupingModelFormat) {
    return Refuse(error, std::string("\"format\" is not \"") + kGroupingModelFormat + "\"");
  }
  const auto version = file.find("format_version");
  if (version == file.end() || !version->is_number_integer() || *version != 1) {
    return Refuse(error, "format_version must be 1");
  }
  if (!file.contains("feature_names") || file["feature_names"] != PairFeatureNames()) {
    return Refuse(error, "trained on other pair features than this build computes");
  }
  const auto threshold = file.find("link_threshold");
  const auto gap = file.find("max_gap_m");
  if (threshold == file.end() || !threshold->is_number() || *threshold < 0 || *threshold > 1) {
    return Refuse(error, "link_threshold must be a number in [0, 1]");
  }
  if (gap == file.end() || !gap->is_number() || *gap < 0 || *gap > 2) {
    return Refuse(error, "max_gap_m must be a number in [0, 2]");
  }
  gbt::Model trees;
  std::string trees_error;
  if (!file.contains("trees") || !gbt::ModelFromJson(file["trees"], &trees, &trees_error)) {
    return Refuse(error, "trees: " + trees_error);
  }
  if (trees.labels.size() != 1 || trees.num_features != PairFeatureNames().size()) {
    return Refuse(error, "trees must have one label over the pair features");
  }
  trees_ = std::move(trees);
  link_threshold_ = threshold->get<float>();
  max_gap_m_ = gap->get<float>();
  return true;
}

const GroupingModel* GroupingModel::Embedded(std::string* error) {
  static std::string load_error;
  static const GroupingModel* const model = []() -> const GroupingModel* {
    load_error = "this build has no grouping model";
    if (kEmbeddedGroupingModelJson.empty()) return nullptr;
    static GroupingModel loaded;
    const auto file = nlohmann::json::parse(kEmbeddedGroupingModelJson, nullptr, false);
    return loaded.Load(file, &load_error) ? &loaded : nullptr;
  }();
  if (model == nullptr && error != nullptr) *error = load_error;
  return model;
}

Eigen::VectorXf GroupingModel::Predict(const Eigen::MatrixXf& features) const {
  return gbt::PredictProbabilities(trees_, features).col(0);
}

nlohmann::json GroupingModelToJson(const gbt::Model& trees, float link_threshold, float max_gap_m,
                                   const nlohmann::json& training) {
  return {{"format", kGroupingModelFormat},
          {"format_version", 1},
          {"feature_names", PairFeatureNames()},
          {"link_threshold", link_threshold},
          {"max_gap_m", max_gap_m},
          {"training", training},
          {"trees", gbt::ModelToJson(trees)}};
}

}  // namespace affmap::plugins
