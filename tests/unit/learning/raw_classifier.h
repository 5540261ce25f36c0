// A classifier plugin instance driven through its raw C ABI, for the plugins' own tests.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sdk/affmap_plugin.h"

namespace affmap {

using nlohmann::json;

/// One plugin instance driven through the raw ABI.
class RawClassifierInstance {
 public:
  RawClassifierInstance(const affmap_plugin_descriptor* descriptor, const char* config)
      : descriptor_(descriptor) {
    instance_ = descriptor_->create(config, &error_);
  }
  RawClassifierInstance(const RawClassifierInstance&) = delete;
  RawClassifierInstance& operator=(const RawClassifierInstance&) = delete;
  ~RawClassifierInstance() {
    if (instance_ != nullptr) descriptor_->destroy(instance_);
  }
  bool created() const { return instance_ != nullptr; }
  std::string error() const { return text_; }

  /// Trains; returns the parameters, or null JSON with error() set.
  json Train(const std::vector<float>& features, const std::vector<uint8_t>& targets, size_t rows,
             size_t cols, size_t labels, const char* options = "{}") {
    char* model = nullptr;
    if (descriptor_->classifier->train(instance_, features.data(), targets.data(), rows, cols,
                                       labels, options, &model, &error_) != 0) {
      return nullptr;
    }
    json parameters = json::parse(model);
    descriptor_->classifier->free_string(instance_, model);
    return parameters;
  }
  bool Load(const json& parameters) {
    return descriptor_->classifier->load(instance_, parameters.dump().c_str(), &error_) == 0;
  }
  /// rows x labels probabilities, or empty with error() set.
  std::vector<float> Predict(const std::vector<float>& features, size_t rows, size_t cols,
                             size_t labels) {
    std::vector<float> out(rows * labels, -1.0f);
    if (descriptor_->classifier->predict(instance_, features.data(), rows, cols, out.data(),
                                         &error_) != 0) {
      return {};
    }
    return out;
  }

 private:
  const affmap_plugin_descriptor* descriptor_ = nullptr;
  void* instance_ = nullptr;
  char text_[512] = {};
  affmap_error error_{text_, sizeof(text_)};
};

}  // namespace affmap
