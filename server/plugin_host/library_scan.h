// Lists the plugin libraries of one folder. Internal to plugin_host.
#pragma once

#include <string>
#include <vector>

namespace affmap::plugin_host_detail {

/// The regular files named *.so directly in folder (not in subfolders), sorted by file name,
/// appended to paths_out. Returns "" on success or why the folder cannot be listed.
std::string ListLibraries(const std::string& folder, std::vector<std::string>* paths_out);

/// The manifest path of a library: "<folder>/<stem>.plugin.json" for "<folder>/<stem>.so".
std::string ManifestPathFor(const std::string& library_path);

}  // namespace affmap::plugin_host_detail
