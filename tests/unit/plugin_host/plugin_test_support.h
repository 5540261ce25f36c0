// Shared helpers for the plugin host tests: the plugin folders, lookups and a temp folder.
#pragma once

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "plugin_host/plugin_host.h"

namespace affmap::testing_plugins {

namespace fs = std::filesystem;

/// The folder of test plugins (good and broken ones) the build writes.
inline std::string TestPluginDir() { return AFFMAP_TEST_PLUGIN_DIR; }
/// The build's plugins/ folder with the four built-in plugins.
inline std::string BuiltinPluginDir() { return AFFMAP_BUILTIN_PLUGIN_DIR; }
/// A test plugin library by file name.
inline std::string TestPlugin(const std::string& file_name) {
  return (fs::path(TestPluginDir()) / file_name).string();
}

/// The entry for a library file name, or nullptr.
inline const PluginInfo* InfoFor(const PluginHost& host, const std::string& file_name) {
  for (const PluginInfo& info : host.plugins()) {
    if (fs::path(info.path).filename() == file_name) return &info;
  }
  return nullptr;
}

/// True when the library at path is currently mapped into this process.
inline bool IsMapped(const std::string& path) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (handle == nullptr) return false;
  dlclose(handle);
  return true;
}

/// A fresh temporary folder, removed at the end of the test.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(fs::temp_directory_path() / (name + "_" + std::to_string(getpid()) + "_" +
                                           std::to_string(reinterpret_cast<uintptr_t>(this)))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempFolder() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace affmap::testing_plugins
