#include "plugin_host/descriptor_check.h"

#include <cstring>

namespace affmap::plugin_host_detail {

namespace {

std::string CheckAbi(const affmap_plugin_descriptor& descriptor) {
  if (AbiSupported(descriptor)) return "";
  return "ABI " + AbiText(descriptor) + " is not supported by this host (" +
         std::to_string(AFFMAP_ABI_MAJOR) + "." + std::to_string(AFFMAP_ABI_MINOR) + ")";
}

std::string CheckFeatureVtable(const affmap_feature_vtable* vtable) {
  if (vtable == nullptr) return "feature plugin without a features vtable";
  if (vtable->num_features == nullptr || vtable->feature_name == nullptr ||
      vtable->compute == nullptr) {
    return "features vtable has a null function";
  }
  return "";
}

std::string CheckClassifierVtable(const affmap_classifier_vtable* vtable) {
  if (vtable == nullptr) return "classifier plugin without a classifier vtable";
  if (vtable->load == nullptr || vtable->train == nullptr || vtable->predict == nullptr ||
      vtable->free_string == nullptr) {
    return "classifier vtable has a null function";
  }
  return "";
}

bool Empty(const char* text) { return text == nullptr || text[0] == '\0'; }

}  // namespace

bool AbiSupported(const affmap_plugin_descriptor& descriptor) {
  return descriptor.abi_major == AFFMAP_ABI_MAJOR && descriptor.abi_minor <= AFFMAP_ABI_MINOR;
}

uint32_t RawKind(const affmap_plugin_descriptor& descriptor) {
  static_assert(sizeof(descriptor.kind) == sizeof(uint32_t));
  uint32_t raw = 0;
  std::memcpy(&raw, &descriptor.kind, sizeof(raw));
  return raw;
}

std::string KindName(const affmap_plugin_descriptor& descriptor) {
  switch (RawKind(descriptor)) {
    case AFFMAP_PLUGIN_FEATURES:
      return "features";
    case AFFMAP_PLUGIN_CLASSIFIER:
      return "classifier";
    default:
      return "";
  }
}

std::string AbiText(const affmap_plugin_descriptor& descriptor) {
  return std::to_string(descriptor.abi_major) + "." + std::to_string(descriptor.abi_minor);
}

std::string CheckDescriptor(const affmap_plugin_descriptor& descriptor) {
  std::string error = CheckAbi(descriptor);
  if (!error.empty()) return error;
  if (KindName(descriptor).empty()) {
    return "unknown plugin kind " + std::to_string(RawKind(descriptor));
  }
  if (Empty(descriptor.name)) return "the descriptor has no name";
  if (Empty(descriptor.version)) return "the descriptor has no version";
  if (descriptor.create == nullptr || descriptor.destroy == nullptr) {
    return "the descriptor lacks create or destroy";
  }
  if (descriptor.kind == AFFMAP_PLUGIN_FEATURES) return CheckFeatureVtable(descriptor.features);
  return CheckClassifierVtable(descriptor.classifier);
}

}  // namespace affmap::plugin_host_detail
