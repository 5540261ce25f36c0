// The versioned model file: a trained classifier's parameters with everything needed to use it
// safely (feature layout, label order, robot profile) and how it was trained and scored.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/scene.h"
#include "core/status.h"
#include "learning/prior_shift.h"

namespace affmap {

/// The value of "format" in every model file.
inline constexpr std::string_view kModelFileFormat = "affmap-model";
/// The format version this code writes for one classifier, and reads.
inline constexpr int kModelFileFormatVersion = 1;
/// The format version of a model that averages several classifiers ("members"); this code
/// reads it too. Builds that know only version 1 refuse it instead of using one member.
inline constexpr int kEnsembleModelFileFormatVersion = 2;

/// Where a model's training data came from.
struct ModelTrainingInfo {
  std::vector<std::string> scenes;  ///< scene names (or folders), in training order
  size_t segments = 0;              ///< training rows
  std::string created_at;           ///< ISO 8601 UTC, e.g. "2024-05-01T12:00:00Z"
};

/// One model file: {"format": "affmap-model", "format_version": 1 (2 with members),
/// "classifier", ...}.
struct ModelFile {
  std::string classifier_name;     ///< the plugin that reads parameters, e.g. "classifier_logreg"
  std::string classifier_version;  ///< that plugin's version at training time
  std::vector<std::string> feature_names;  ///< the feature columns, in order
  std::vector<std::string> labels{kLabelNames.begin(), kLabelNames.end()};  ///< the six names
  RobotProfile robot_profile;              ///< the profile the training labels were computed with
  std::string entropy_form = "bernoulli";  ///< how consumers turn probabilities into entropy
  ModelTrainingInfo training;
  nlohmann::json metrics = nlohmann::json::object();     ///< Table2ToJson of the evaluation, or {}
  nlohmann::json parameters = nlohmann::json::object();  ///< the classifier plugin's own object
  /// Two or more: the model is the mean of these classifiers' log-odds (each the plugin's own
  /// object, trained as ensemble.h describes), and a read file's parameters is the first of
  /// them (the file does not repeat it). Empty for one classifier.
  std::vector<nlohmann::json> members;
  /// Added to the classifier's log-odds of each label before use (a prior shift, see
  /// prior_shift.h); all zero in files that predate it.
  LogOddsOffsets log_odds_offsets{};
  /// The pipeline it was trained under (pipeline_record.h), {} in files that predate it.
  nlohmann::json pipeline = nlohmann::json::object();
};

/// The model file as JSON.
nlohmann::json ModelFileToJson(const ModelFile& model);
/// Reads a model file's JSON: kUnsupported for another format or version, kInvalidArgument for
/// missing, mistyped or misplaced keys (parameters in version 2, members in version 1),
/// kInvalidValue for labels other than the six in their order.
Result<ModelFile> ModelFileFromJson(const nlohmann::json& model_json);

/// The model file as JSON text (indented).
std::string ModelFileToString(const ModelFile& model);
/// Parses JSON text into a model file.
Result<ModelFile> ParseModelFile(std::string_view text);

/// Writes the model file at path (the folder must exist).
Status SaveModelFile(const ModelFile& model, const std::filesystem::path& path);
/// Reads the model file at path (kNotFound when it cannot be opened).
Result<ModelFile> LoadModelFile(const std::filesystem::path& path);

/// Ok when feature_names equals the model's layout; otherwise kInvalidValue naming the first
/// index where they differ (and both counts when the counts differ).
Status CheckFeatureLayout(const ModelFile& model, const std::vector<std::string>& feature_names);

/// The current time as ISO 8601 UTC with seconds, for ModelTrainingInfo::created_at.
std::string CurrentUtcTimestamp();

}  // namespace affmap
