// Adapts a C++ feature extractor to the C plugin ABI. A plugin writes a class with
//   explicit Extractor(const std::string& config_json);          // may throw on bad config
//   const std::vector<std::string>& names() const;
//   void Compute(const affmap_segmented_view&, float* out) const;  // may throw
// and defines its descriptor function with AFFMAP_DEFINE_FEATURE_PLUGIN.
#pragma once

#include <exception>
#include <string>
#include <vector>

#include "sdk/affmap_plugin.h"
#include "sdk/plugin_util.h"

namespace affmap::plugins {

/// The vtable and lifetime functions for an extractor class; nothing throws across the ABI.
template <typename Extractor>
struct FeaturePluginAdapter {
  static void* Create(const char* config_json, affmap_error* err) {
    try {
      return new Extractor(config_json != nullptr ? config_json : "{}");
    } catch (const std::exception& error) {
      sdk::Fail(err, error.what());
      return nullptr;
    }
  }
  static void Destroy(void* self) { delete static_cast<Extractor*>(self); }
  static size_t NumFeatures(void* self) { return static_cast<Extractor*>(self)->names().size(); }
  static const char* FeatureName(void* self, size_t i) {
    const auto& names = static_cast<Extractor*>(self)->names();
    return i < names.size() ? names[i].c_str() : nullptr;
  }
  static int Compute(void* self, const affmap_segmented_view* view, float* out, affmap_error* err) {
    if (view == nullptr || out == nullptr) return sdk::Fail(err, "null view or output");
    try {
      static_cast<Extractor*>(self)->Compute(*view, out);
      return 0;
    } catch (const std::exception& error) {
      return sdk::Fail(err, error.what());
    }
  }
  static constexpr affmap_feature_vtable kVtable = {&NumFeatures, &FeatureName, &Compute};
};

}  // namespace affmap::plugins

/// Defines `extern "C" const affmap_plugin_descriptor* <name>_descriptor(void)`.
#define AFFMAP_DEFINE_FEATURE_PLUGIN(name, version, Extractor)                             \
  extern "C" const affmap_plugin_descriptor* name##_descriptor(void) {                     \
    using Adapter = ::affmap::plugins::FeaturePluginAdapter<Extractor>;                    \
    static const affmap_plugin_descriptor descriptor = {                                   \
        AFFMAP_ABI_MAJOR, AFFMAP_ABI_MINOR, AFFMAP_PLUGIN_FEATURES, #name, version,        \
        &Adapter::Create, &Adapter::Destroy, &Adapter::kVtable, nullptr};                   \
    return &descriptor;                                                                    \
  }
