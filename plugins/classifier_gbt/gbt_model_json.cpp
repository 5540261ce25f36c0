#include "gbt_model_json.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "classifier_checks.h"
#include "gbt_options.h"

namespace affmap::gbt {
namespace {

using classifier::Refuse;
using nlohmann::json;

constexpr const char* kModelKind = "gradient_boosted_trees";
constexpr int kParametersVersion = 1;
constexpr const char* kNodeArrays[] = {"feature", "threshold", "left", "right", "value"};

json TreeToJson(const RegressionTree& tree) {
  json feature = json::array(), threshold = json::array(), left = json::array(),
       right = json::array(), value = json::array();
  for (const TreeNode& node : tree.nodes) {
    feature.push_back(node.feature);
    threshold.push_back(node.threshold);
    left.push_back(node.left);
    right.push_back(node.right);
    value.push_back(node.value);
  }
  return {{"feature", feature},
          {"threshold", threshold},
          {"left", left},
          {"right", right},
          {"value", value}};
}

/// A number a float holds without turning infinite.
bool IsFinite(const json& value) {
  return value.is_number() && std::abs(value.get<double>()) <= std::numeric_limits<float>::max();
}

/// A split's child index must point forward in the array, so evaluation always ends.
bool ValidChild(const json& value, size_t node, size_t num_nodes) {
  return value.is_number_integer() && value.get<long long>() > static_cast<long long>(node) &&
         value.get<long long>() < static_cast<long long>(num_nodes);
}

bool NodeFromJson(const json& arrays, size_t i, size_t num_features, const std::string& key,
                  TreeNode* node, std::string* error) {
  const json& feature = arrays["feature"][i];
  const size_t n = arrays["feature"].size();
  const std::string where = key + " node " + std::to_string(i);
  if (!feature.is_number_integer() || feature.get<long long>() < -1 ||
      feature.get<long long>() >= static_cast<long long>(num_features)) {
    return Refuse(error, where + ": feature must be -1 (leaf) or a feature index");
  }
  if (!IsFinite(arrays["threshold"][i]) || !IsFinite(arrays["value"][i])) {
    return Refuse(error, where + ": threshold and value must be finite numbers");
  }
  node->feature = feature.get<int>();
  node->threshold = arrays["threshold"][i].get<float>();
  node->value = arrays["value"][i].get<float>();
  if (node->feature < 0) return true;
  if (!ValidChild(arrays["left"][i], i, n) || !ValidChild(arrays["right"][i], i, n)) {
    return Refuse(error, where + ": left and right must index later nodes");
  }
  node->left = arrays["left"][i].get<int>();
  node->right = arrays["right"][i].get<int>();
  return true;
}

bool TreeFromJson(const json& arrays, size_t num_features, const std::string& key,
                  RegressionTree* tree, std::string* error) {
  if (!arrays.is_object()) return Refuse(error, key + " must be an object");
  size_t num_nodes = 0;
  for (const char* name : kNodeArrays) {
    if (!arrays.contains(name) || !arrays[name].is_array() || arrays[name].empty() ||
        (num_nodes != 0 && arrays[name].size() != num_nodes)) {
      return Refuse(error, key + "." + name + " must be a non-empty array as long as the others");
    }
    num_nodes = arrays[name].size();
  }
  tree->nodes.resize(num_nodes);
  for (size_t i = 0; i < num_nodes; ++i) {
    if (!NodeFromJson(arrays, i, num_features, key, &tree->nodes[i], error)) return false;
  }
  return true;
}

/// The unsigned count under key, or 0 when it is absent or not one.
size_t CountOrZero(const json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_number_unsigned() ? it->get<size_t>() : 0;
}

bool LabelFromJson(const json& value, size_t num_features, const std::string& key,
                   LabelEnsemble* label, std::string* error) {
  if (!value.is_object()) return Refuse(error, key + " must be an object");
  if (!IsFinite(value.value("base_score", json()))) {
    return Refuse(error, key + ".base_score must be a finite number");
  }
  const json trees = value.value("trees", json());
  if (!trees.is_array() || trees.empty()) {
    return Refuse(error, key + ".trees must be a non-empty array");
  }
  label->base_score = value["base_score"].get<double>();
  label->positives = CountOrZero(value, "positives");
  label->trees.resize(trees.size());
  for (size_t t = 0; t < trees.size(); ++t) {
    const std::string tree_key = key + ".trees[" + std::to_string(t) + "]";
    if (!TreeFromJson(trees[t], num_features, tree_key, &label->trees[t], error)) return false;
  }
  return true;
}

}  // namespace

json ModelToJson(const Model& model) {
  json labels = json::array();
  for (const LabelEnsemble& label : model.labels) {
    json trees = json::array();
    for (const RegressionTree& tree : label.trees) trees.push_back(TreeToJson(tree));
    labels.push_back(
        {{"base_score", label.base_score}, {"positives", label.positives}, {"trees", trees}});
  }
  return {{"model", kModelKind},
          {"parameters_version", kParametersVersion},
          {"num_features", model.num_features},
          {"training_rows", model.training_rows},
          {"options", BoostOptionsToJson(model.options)},
          {"labels", labels}};
}

bool ModelFromJson(const json& parameters, Model* model, std::string* error) {
  const auto kind = parameters.is_object() ? parameters.find("model") : parameters.end();
  if (kind == parameters.end() || !kind->is_string() || kind->get<std::string>() != kModelKind) {
    return Refuse(error, std::string("parameters.model must be \"") + kModelKind + "\"");
  }
  const json version = parameters.value("parameters_version", json());
  if (!version.is_number_integer() || version.get<long long>() != kParametersVersion) {
    return Refuse(error,
                  "parameters.parameters_version must be " + std::to_string(kParametersVersion));
  }
  const json num_features = parameters.value("num_features", json());
  if (!num_features.is_number_unsigned()) {
    return Refuse(error, "parameters.num_features must be an integer >= 0");
  }
  Model loaded;
  loaded.num_features = num_features.get<size_t>();
  const json labels = parameters.value("labels", json());
  if (!labels.is_array() || labels.empty()) {
    return Refuse(error, "parameters.labels must be a non-empty array");
  }
  loaded.labels.resize(labels.size());
  for (size_t i = 0; i < labels.size(); ++i) {
    const std::string key = "labels[" + std::to_string(i) + "]";
    if (!LabelFromJson(labels[i], loaded.num_features, key, &loaded.labels[i], error)) {
      return false;
    }
  }
  loaded.training_rows = CountOrZero(parameters, "training_rows");
  if (parameters.contains("options") &&
      !ParseBoostOptions(parameters["options"], BoostOptions{}, &loaded.options, error)) {
    *error = "parameters.options: " + *error;
    return false;
  }
  *model = std::move(loaded);
  return true;
}

}  // namespace affmap::gbt
