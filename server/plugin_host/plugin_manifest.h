// Reads the manifest beside a plugin library ("<stem>.plugin.json"). Internal to plugin_host.
#pragma once

#include <string>

namespace affmap::plugin_host_detail {

/// The fields of a plugin manifest; each is "" when the manifest leaves it out.
struct PluginManifest {
  bool present = false;  ///< false when there is no manifest file
  std::string text;      ///< the file's text, as read
  std::string name;
  std::string kind;  ///< "features" or "classifier"
  std::string version;
  std::string abi;  ///< "major.minor"
  std::string library;
  std::string description;
};

/// Reads manifest_path if it exists. A missing file is not an error (present stays false).
/// Returns "" on success, or why the manifest is unusable: unreadable, not JSON, not an object,
/// a field that is not a string, an unknown kind, or a "library" other than library_file_name.
std::string ReadManifest(const std::string& manifest_path, const std::string& library_file_name,
                         PluginManifest* manifest_out);

}  // namespace affmap::plugin_host_detail
