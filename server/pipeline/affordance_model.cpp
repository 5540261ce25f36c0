#include "pipeline/affordance_model.h"

#include <string_view>

#include "learning/ensemble.h"

namespace affmap {

/// Defined in the generated embedded_model.cpp (empty when the build had no default model).
extern const std::string_view kEmbeddedDefaultModelJson;

namespace {

/// One classifier of descriptor per member of the model (two or more), else one of its
/// parameters; a member that does not load is named.
Result<std::vector<Classifier>> LoadClassifiers(const ModelFile& model,
                                                const affmap_plugin_descriptor* descriptor) {
  const bool ensemble = model.members.size() >= 2;
  const size_t count = ensemble ? model.members.size() : 1;
  std::vector<Classifier> classifiers;
  for (size_t member = 0; member < count; ++member) {
    auto classifier = Classifier::Create(descriptor);
    if (!classifier.ok()) return classifier.status();
    Status loaded = classifier->Load(ensemble ? model.members[member] : model.parameters);
    if (!loaded.ok() && !ensemble) return loaded;
    if (!loaded.ok()) {
      return Status(loaded.code(), MemberName(static_cast<int>(member), static_cast<int>(count)) +
                                       ": " + loaded.message());
    }
    classifiers.push_back(std::move(classifier).value());
  }
  return classifiers;
}

}  // namespace

Result<AffordanceModel> AffordanceModel::Create(ModelFile model,
                                                const std::vector<std::string>& feature_names,
                                                const affmap_plugin_descriptor* classifier_plugin) {
  if (Status layout = CheckFeatureLayout(model, feature_names); !layout.ok()) return layout;
  const affmap_plugin_descriptor* descriptor =
      classifier_plugin != nullptr ? classifier_plugin
                                   : BuiltinClassifierDescriptor(model.classifier_name);
  if (descriptor == nullptr || model.classifier_name != descriptor->name) {
    return Status(ErrorCode::kUnsupported,
                  "model needs classifier " + model.classifier_name + ", this build has " +
                      (descriptor == nullptr ? "no such plugin" : descriptor->name));
  }
  auto classifiers = LoadClassifiers(model, descriptor);
  if (!classifiers.ok()) return classifiers.status();
  return AffordanceModel(std::move(model), std::move(classifiers).value());
}

Result<std::vector<LabelProbabilities>> AffordanceModel::Predict(
    const Eigen::MatrixXf& features) const {
  if (features.rows() == 0) return std::vector<LabelProbabilities>();
  auto probabilities = PredictMeanLogOdds(classifiers_, features);
  if (probabilities.ok()) ApplyLogOddsOffsets(file_.log_odds_offsets, &*probabilities);
  return probabilities;
}

Result<ModelFile> EmbeddedDefaultModel() {
  if (kEmbeddedDefaultModelJson.empty()) {
    return Status(ErrorCode::kNotFound, "this build has no embedded default model");
  }
  return ParseModelFile(kEmbeddedDefaultModelJson);
}

}  // namespace affmap
