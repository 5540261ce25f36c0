#include "plugin_host/plugin_host.h"

#include <dlfcn.h>

#include <filesystem>

#include "plugin_host/descriptor_check.h"
#include "plugin_host/library_scan.h"
#include "plugin_host/plugin_manifest.h"
#include "plugin_host/plugin_trial.h"

namespace affmap {

namespace {

using plugin_host_detail::PluginManifest;

constexpr const char* kEntrySymbol = "affmap_plugin_v1";

std::string DlErrorText(const char* fallback) {
  const char* text = dlerror();
  return text != nullptr ? text : fallback;
}

// The manifest and the descriptor must agree on what the plugin is.
std::string CheckManifestAgrees(const PluginManifest& manifest, const PluginInfo& info) {
  if (!manifest.name.empty() && manifest.name != info.name) {
    return "manifest name \"" + manifest.name + "\" differs from the plugin's \"" + info.name +
           "\"";
  }
  if (!manifest.kind.empty() && manifest.kind != info.kind) {
    return "manifest kind \"" + manifest.kind + "\" differs from the plugin's \"" + info.kind +
           "\"";
  }
  return "";
}

// Resolves the entry point and calls it; nullptr and *error_out on failure.
const affmap_plugin_descriptor* ReadDescriptor(void* handle, std::string* error_out) {
  dlerror();
  void* symbol = dlsym(handle, kEntrySymbol);
  if (symbol == nullptr) {
    *error_out = std::string("missing symbol ") + kEntrySymbol;
    return nullptr;
  }
  auto entry = reinterpret_cast<affmap_plugin_entry_fn>(symbol);
  const affmap_plugin_descriptor* descriptor = nullptr;
  try {
    descriptor = entry();
  } catch (...) {
    *error_out = std::string(kEntrySymbol) + " threw an exception";
    return nullptr;
  }
  if (descriptor == nullptr) *error_out = std::string(kEntrySymbol) + " returned no descriptor";
  return descriptor;
}

// Fills info from a descriptor and checks it; "" when the host can use the plugin. Reads only
// the ABI numbers of a descriptor whose ABI the host does not support (its layout may differ).
std::string InspectDescriptor(const affmap_plugin_descriptor& descriptor,
                              const PluginManifest& manifest, PluginInfo* info) {
  info->abi = plugin_host_detail::AbiText(descriptor);
  if (!plugin_host_detail::AbiSupported(descriptor)) {
    return plugin_host_detail::CheckDescriptor(descriptor);
  }
  // What the descriptor says replaces the manifest's guesses, where it says something.
  if (descriptor.name != nullptr && descriptor.name[0] != '\0') info->name = descriptor.name;
  std::string kind = plugin_host_detail::KindName(descriptor);
  if (!kind.empty()) info->kind = kind;
  if (descriptor.version != nullptr && descriptor.version[0] != '\0') {
    info->version = descriptor.version;
  }
  std::string error = plugin_host_detail::CheckDescriptor(descriptor);
  return error.empty() ? CheckManifestAgrees(manifest, *info) : error;
}

// "" unless a loaded plugin already has this name.
std::string CheckNameIsNew(const std::vector<PluginInfo>& infos, const std::string& name) {
  for (const PluginInfo& info : infos) {
    if (info.loaded && info.name == name) {
      return "a plugin named " + name + " is already loaded (from " + info.path + ")";
    }
  }
  return "";
}

}  // namespace

std::unique_ptr<PluginHost> PluginHost::LoadFolders(const std::vector<std::string>& folders) {
  std::unique_ptr<PluginHost> host(new PluginHost());
  for (const std::string& folder : folders) {
    std::vector<std::string> paths;
    std::string error = plugin_host_detail::ListLibraries(folder, &paths);
    if (!error.empty()) {
      PluginInfo info;
      info.path = folder;
      info.error = error;
      host->infos_.push_back(std::move(info));
    }
    for (const std::string& path : paths) host->LoadLibrary(path);
  }
  return host;
}

PluginHost::~PluginHost() {
  for (auto it = loaded_.rbegin(); it != loaded_.rend(); ++it) dlclose(it->handle);
}

const affmap_plugin_descriptor* PluginHost::Find(affmap_plugin_kind kind,
                                                 const std::string& name) const {
  for (const Loaded& loaded : loaded_) {
    if (loaded.descriptor->kind == kind && name == loaded.descriptor->name) {
      return loaded.descriptor;
    }
  }
  return nullptr;
}

void PluginHost::LoadLibrary(const std::string& path) {
  PluginInfo info;
  info.path = path;
  std::string file_name = std::filesystem::path(path).filename().string();
  auto skip = [&](const std::string& reason) {
    info.error = file_name + ": " + reason;
    infos_.push_back(std::move(info));
  };

  PluginManifest manifest;
  std::string error = plugin_host_detail::ReadManifest(plugin_host_detail::ManifestPathFor(path),
                                                       file_name, &manifest);
  info.manifest_json = manifest.text;
  info.name = manifest.name;
  info.kind = manifest.kind;
  info.version = manifest.version;
  info.abi = manifest.abi;
  if (!error.empty()) return skip(error);

  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) return skip("cannot load: " + DlErrorText("dlopen failed"));
  const affmap_plugin_descriptor* descriptor = ReadDescriptor(handle, &error);
  if (descriptor != nullptr) error = InspectDescriptor(*descriptor, manifest, &info);
  if (error.empty()) error = CheckNameIsNew(infos_, info.name);
  if (error.empty()) error = plugin_host_detail::TryInstance(*descriptor, &info.feature_names);
  if (!error.empty()) {
    dlclose(handle);
    return skip(error);
  }
  info.loaded = true;
  loaded_.push_back({handle, descriptor});
  infos_.push_back(std::move(info));
}

}  // namespace affmap
