// Loads feature and classifier plugins from folders at start: dlopen, the affmap_plugin_v1
// entry point, the ABI check and the manifest beside each library ("<stem>.plugin.json" for
// "<stem>.so", so several plugins share a folder). A broken plugin is recorded with the reason
// and skipped (its library closed again); the host runs on.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sdk/affmap_plugin.h"

namespace affmap {

/// What the host knows of one plugin library, loaded or skipped.
struct PluginInfo {
  std::string path;  ///< the library file
  std::string name;  ///< from the descriptor (or the manifest when skipped before loading)
  std::string kind;  ///< "features" or "classifier" ("" when unknown)
  std::string version;
  std::string abi;  ///< "major.minor" the plugin declares ("" when unknown)
  bool loaded = false;
  std::string error;  ///< why skipped: "<file name>: <reason>", or a folder's problem ("" if ok)
  std::string manifest_json;               ///< the <stem>.plugin.json text ("" when absent)
  std::vector<std::string> feature_names;  ///< for feature plugins (from a test instance)
};

/// The plugins found in some folders. Owns the library handles (dlclose on destruction), so
/// descriptors stay valid while the host lives.
class PluginHost {
 public:
  /// Scans each folder (non-recursive) for *.so files, in name order, and loads each one:
  /// reads its manifest if present (a broken one skips the plugin), dlopens it (RTLD_NOW |
  /// RTLD_LOCAL), checks the descriptor (ABI major equal, minor not newer, known kind, name,
  /// version, create/destroy and the kind's vtable complete, agreeing with the manifest), then
  /// makes and destroys one instance with config "{}" (reading a feature plugin's names).
  /// A plugin whose name repeats one already loaded is skipped. A missing folder is recorded
  /// as an entry with only path and error set, not fatal.
  static std::unique_ptr<PluginHost> LoadFolders(const std::vector<std::string>& folders);
  ~PluginHost();
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;

  /// The loaded plugin of that kind and name, or nullptr.
  const affmap_plugin_descriptor* Find(affmap_plugin_kind kind, const std::string& name) const;
  /// Every library seen, loaded or skipped, in load order.
  const std::vector<PluginInfo>& plugins() const { return infos_; }

 private:
  PluginHost() = default;
  struct Loaded {
    void* handle;
    const affmap_plugin_descriptor* descriptor;
  };
  void LoadLibrary(const std::string& path);
  std::vector<Loaded> loaded_;
  std::vector<PluginInfo> infos_;
};

}  // namespace affmap
