#include "plugin_host/library_scan.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace affmap::plugin_host_detail {

namespace fs = std::filesystem;

std::string ListLibraries(const std::string& folder, std::vector<std::string>* paths_out) {
  std::error_code error;
  if (!fs::exists(folder, error)) return "plugin folder " + folder + " does not exist";
  if (!fs::is_directory(folder, error)) return "plugin folder " + folder + " is not a folder";
  fs::directory_iterator it(folder, error);
  if (error) return "cannot list plugin folder " + folder + ": " + error.message();
  std::vector<fs::path> found;
  for (; it != fs::directory_iterator(); it.increment(error)) {
    const fs::path& path = it->path();
    std::error_code type_error;
    if (path.extension() == ".so" && fs::is_regular_file(path, type_error)) found.push_back(path);
  }
  if (error) return "cannot list plugin folder " + folder + ": " + error.message();
  std::sort(found.begin(), found.end(), [](const fs::path& a, const fs::path& b) {
    return a.filename().string() < b.filename().string();
  });
  for (const fs::path& path : found) paths_out->push_back(path.string());
  return "";
}

std::string ManifestPathFor(const std::string& library_path) {
  fs::path path(library_path);
  return (path.parent_path() / (path.stem().string() + ".plugin.json")).string();
}

}  // namespace affmap::plugin_host_detail
