#include "plugin_host/plugin_trial.h"

#include <cstring>

namespace affmap::plugin_host_detail {

namespace {

// More features than this from one plugin means a broken num_features.
constexpr size_t kMaxFeatures = 100000;
constexpr size_t kErrorCapacity = 1024;

// Destroys the trial instance however the trial ends.
struct InstanceGuard {
  void (*destroy)(void*);
  void* instance;
  ~InstanceGuard() { destroy(instance); }
};

std::string ReadFeatureNames(const affmap_feature_vtable& vtable, void* instance,
                             std::vector<std::string>* names_out) {
  size_t count = vtable.num_features(instance);
  if (count == 0) return "the plugin declares no features";
  if (count > kMaxFeatures) return "the plugin declares " + std::to_string(count) + " features";
  std::vector<std::string> names;
  for (size_t i = 0; i < count; ++i) {
    const char* name = vtable.feature_name(instance, i);
    if (name == nullptr || name[0] == '\0') {
      return "feature " + std::to_string(i) + " has no name";
    }
    names.emplace_back(name);
  }
  *names_out = std::move(names);
  return "";
}

std::string CreateAndInspect(const affmap_plugin_descriptor& descriptor,
                             std::vector<std::string>* feature_names_out) {
  char text[kErrorCapacity] = {};
  affmap_error error{text, sizeof(text)};
  void* instance = descriptor.create("{}", &error);
  if (instance == nullptr) {
    text[kErrorCapacity - 1] = '\0';
    return std::string("create failed: ") + (text[0] != '\0' ? text : "(no message)");
  }
  InstanceGuard guard{descriptor.destroy, instance};
  if (descriptor.kind != AFFMAP_PLUGIN_FEATURES) return "";
  return ReadFeatureNames(*descriptor.features, instance, feature_names_out);
}

}  // namespace

std::string TryInstance(const affmap_plugin_descriptor& descriptor,
                        std::vector<std::string>* feature_names_out) {
  try {
    return CreateAndInspect(descriptor, feature_names_out);
  } catch (...) {
    return "an exception escaped the plugin during its trial";
  }
}

}  // namespace affmap::plugin_host_detail
