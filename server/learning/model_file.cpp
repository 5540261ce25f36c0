#include "learning/model_file.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <set>
#include <sstream>

namespace affmap {
namespace {

using nlohmann::json;

Status MissingOrMistyped(const std::string& key, const char* expected) {
  return Status(ErrorCode::kInvalidArgument, "model file: " + key + " must be " + expected);
}

Result<std::string> ReadString(const json& object, const std::string& key,
                               const std::string& path) {
  if (!object.contains(key) || !object.at(key).is_string()) {
    return MissingOrMistyped(path + key, "a string");
  }
  return object.at(key).get<std::string>();
}

Result<std::vector<std::string>> ReadStringArray(const json& object, const std::string& key,
                                                 const std::string& path) {
  if (!object.contains(key) || !object.at(key).is_array()) {
    return MissingOrMistyped(path + key, "an array of strings");
  }
  std::vector<std::string> values;
  for (const auto& value : object.at(key)) {
    if (!value.is_string()) return MissingOrMistyped(path + key, "an array of strings");
    values.push_back(value.get<std::string>());
  }
  return values;
}

Status CheckFormat(const json& j) {
  if (!j.is_object()) return MissingOrMistyped("the top level", "an object");
  if (j.value("format", std::string()) != kModelFileFormat) {
    return Status(ErrorCode::kUnsupported, "not an affmap model file (format must be \"" +
                                               std::string(kModelFileFormat) + "\")");
  }
  if (!j.contains("format_version") || !j.at("format_version").is_number_integer()) {
    return MissingOrMistyped("format_version", "an integer");
  }
  const int version = j.at("format_version").get<int>();
  if (version != kModelFileFormatVersion && version != kEnsembleModelFileFormatVersion) {
    return Status(ErrorCode::kUnsupported, "model file format_version " + std::to_string(version) +
                                               " is not supported (this build reads " +
                                               std::to_string(kModelFileFormatVersion) + " and " +
                                               std::to_string(kEnsembleModelFileFormatVersion) +
                                               ")");
  }
  return Status::Ok();
}

Status CheckLabels(const std::vector<std::string>& labels) {
  bool same = labels.size() == kLabelNames.size();
  for (size_t i = 0; same && i < labels.size(); ++i) same = labels[i] == kLabelNames[i];
  if (same) return Status::Ok();
  std::string expected;
  for (const auto& name : kLabelNames) {
    expected += (expected.empty() ? "" : ", ") + std::string(name);
  }
  return Status(ErrorCode::kInvalidValue, "model file: labels must be, in order: " + expected);
}

Status CheckUniqueFeatures(const std::vector<std::string>& names) {
  std::set<std::string> seen;
  for (const auto& name : names) {
    if (!seen.insert(name).second) {
      return Status(ErrorCode::kInvalidValue, "model file: feature '" + name + "' appears twice");
    }
  }
  return Status::Ok();
}

Status ReadClassifier(const json& j, ModelFile* model) {
  if (!j.contains("classifier") || !j.at("classifier").is_object()) {
    return MissingOrMistyped("classifier", "an object");
  }
  auto name = ReadString(j.at("classifier"), "name", "classifier.");
  if (!name.ok()) return name.status();
  auto version = ReadString(j.at("classifier"), "version", "classifier.");
  if (!version.ok()) return version.status();
  model->classifier_name = *name;
  model->classifier_version = *version;
  return Status::Ok();
}

Status ReadTraining(const json& j, ModelTrainingInfo* training) {
  if (!j.contains("training")) return Status::Ok();
  const json& object = j.at("training");
  if (!object.is_object()) return MissingOrMistyped("training", "an object");
  if (object.contains("scenes")) {
    auto scenes = ReadStringArray(object, "scenes", "training.");
    if (!scenes.ok()) return scenes.status();
    training->scenes = *scenes;
  }
  if (object.contains("segments") && !object.at("segments").is_number_unsigned()) {
    return MissingOrMistyped("training.segments", "a non-negative integer");
  }
  training->segments = object.value("segments", size_t{0});
  if (object.contains("created_at") && !object.at("created_at").is_string()) {
    return MissingOrMistyped("training.created_at", "a string");
  }
  training->created_at = object.value("created_at", std::string());
  return Status::Ok();
}

Status ReadLayout(const json& j, ModelFile* model) {
  auto features = ReadStringArray(j, "feature_names", "");
  if (!features.ok()) return features.status();
  if (Status status = CheckUniqueFeatures(*features); !status.ok()) return status;
  auto labels = ReadStringArray(j, "labels", "");
  if (!labels.ok()) return labels.status();
  if (Status status = CheckLabels(*labels); !status.ok()) return status;
  model->feature_names = *features;
  model->labels = *labels;
  return Status::Ok();
}

Status ReadProfileAndEntropy(const json& j, ModelFile* model) {
  if (j.contains("robot_profile")) {
    auto profile = RobotProfileFromJson(j.at("robot_profile"));
    if (!profile.ok()) return profile.status();
    model->robot_profile = *profile;
  }
  if (!j.contains("entropy_form")) return Status::Ok();
  auto entropy_form = ReadString(j, "entropy_form", "");
  if (!entropy_form.ok()) return entropy_form.status();
  if (entropy_form->empty()) return MissingOrMistyped("entropy_form", "a non-empty string");
  model->entropy_form = *entropy_form;
  return Status::Ok();
}

bool IsEnsembleFile(const json& j) {
  return j.at("format_version").get<int>() == kEnsembleModelFileFormatVersion;
}

Status ReadResults(const json& j, ModelFile* model) {
  if (!IsEnsembleFile(j)) {
    if (!j.contains("parameters") || !j.at("parameters").is_object()) {
      return MissingOrMistyped("parameters", "an object");
    }
    model->parameters = j.at("parameters");
  }
  model->metrics = j.value("metrics", json::object());
  if (!model->metrics.is_object()) return MissingOrMistyped("metrics", "an object");
  model->pipeline = j.value("pipeline", json::object());
  if (!model->pipeline.is_object()) return MissingOrMistyped("pipeline", "an object");
  return Status::Ok();
}

/// The members of a version 2 file (two or more objects, the first its parameters, which it
/// does not repeat); a version 1 file has none.
Status ReadMembers(const json& j, ModelFile* model) {
  if (!IsEnsembleFile(j)) {
    if (j.contains("members")) {
      return MissingOrMistyped("members", "absent in a format_version 1 file");
    }
    return Status::Ok();
  }
  const auto is_object = [](const json& member) { return member.is_object(); };
  if (!j.contains("members") || !j.at("members").is_array() || j.at("members").size() < 2 ||
      !std::all_of(j.at("members").begin(), j.at("members").end(), is_object)) {
    return MissingOrMistyped("members",
                             "an array of two or more objects in a format_version 2 file");
  }
  if (j.contains("parameters")) {
    return MissingOrMistyped("parameters", "absent in a format_version 2 file (members hold them)");
  }
  model->members = j.at("members").get<std::vector<json>>();
  model->parameters = model->members.front();
  return Status::Ok();
}

/// The optional per-label offsets; zeros when the file has none.
Status ReadLogOddsOffsets(const json& j, ModelFile* model) {
  if (!j.contains("log_odds_offsets")) return Status::Ok();
  const json& offsets = j.at("log_odds_offsets");
  const auto finite = [](const json& value) {
    return value.is_number() && std::isfinite(value.get<double>());
  };
  if (!offsets.is_array() || offsets.size() != kNumLabels ||
      !std::all_of(offsets.begin(), offsets.end(), finite)) {
    const std::string expected = "an array of " + std::to_string(kNumLabels) + " finite numbers";
    return MissingOrMistyped("log_odds_offsets", expected.c_str());
  }
  for (int label = 0; label < kNumLabels; ++label) {
    model->log_odds_offsets[label] = offsets[label].get<double>();
  }
  return Status::Ok();
}

}  // namespace

nlohmann::json ModelFileToJson(const ModelFile& model) {
  const bool ensemble = model.members.size() >= 2;
  json file = {
      {"format", kModelFileFormat},
      {"format_version", ensemble ? kEnsembleModelFileFormatVersion : kModelFileFormatVersion},
      {"classifier", {{"name", model.classifier_name}, {"version", model.classifier_version}}},
      {"feature_names", model.feature_names},
      {"labels", model.labels},
      {"robot_profile", RobotProfileToJson(model.robot_profile)},
      {"entropy_form", model.entropy_form},
      {"training",
       {{"scenes", model.training.scenes},
        {"segments", model.training.segments},
        {"created_at", model.training.created_at}}},
      {"metrics", model.metrics},
      {"parameters", model.parameters},
      {"log_odds_offsets", model.log_odds_offsets},
      {"pipeline", model.pipeline}};
  if (ensemble) {
    file.erase("parameters");
    file["members"] = model.members;
  }
  return file;
}

Result<ModelFile> ModelFileFromJson(const nlohmann::json& model_json) {
  if (Status status = CheckFormat(model_json); !status.ok()) return status;
  ModelFile model;
  for (auto read : {&ReadClassifier, &ReadLayout, &ReadProfileAndEntropy, &ReadResults,
                    &ReadMembers, &ReadLogOddsOffsets}) {
    if (Status status = read(model_json, &model); !status.ok()) return status;
  }
  if (Status status = ReadTraining(model_json, &model.training); !status.ok()) return status;
  return model;
}

std::string ModelFileToString(const ModelFile& model) { return ModelFileToJson(model).dump(1); }

Result<ModelFile> ParseModelFile(std::string_view text) {
  const json parsed = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded()) {
    return Status(ErrorCode::kInvalidArgument, "model file is not valid JSON");
  }
  return ModelFileFromJson(parsed);
}

Status SaveModelFile(const ModelFile& model, const std::filesystem::path& path) {
  std::ofstream file(path);
  if (!file) return Status(ErrorCode::kIo, "cannot write " + path.string());
  file << ModelFileToString(model) << "\n";
  return file ? Status::Ok() : Status(ErrorCode::kIo, "write failed: " + path.string());
}

Result<ModelFile> LoadModelFile(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) return Status(ErrorCode::kNotFound, "cannot open " + path.string());
  std::stringstream text;
  text << file.rdbuf();
  Result<ModelFile> model = ParseModelFile(text.str());
  if (model.ok()) return model;
  return Status(model.status().code(), path.string() + ": " + model.status().message());
}

Status CheckFeatureLayout(const ModelFile& model, const std::vector<std::string>& feature_names) {
  const std::vector<std::string>& expected = model.feature_names;
  const size_t common = std::min(expected.size(), feature_names.size());
  size_t first = 0;
  while (first < common && expected[first] == feature_names[first]) ++first;
  if (first == common && expected.size() == feature_names.size()) return Status::Ok();
  std::string message = "feature layout differs from the model's";
  if (expected.size() != feature_names.size()) {
    message += ": the model has " + std::to_string(expected.size()) + " features, the input has " +
               std::to_string(feature_names.size());
  }
  const auto name_at = [](const std::vector<std::string>& names, size_t i) {
    return i < names.size() ? "'" + names[i] + "'" : std::string("nothing");
  };
  message += "; first difference at index " + std::to_string(first) + ": the model has " +
             name_at(expected, first) + ", the input has " + name_at(feature_names, first);
  return Status(ErrorCode::kInvalidValue, message);
}

std::string CurrentUtcTimestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace affmap
