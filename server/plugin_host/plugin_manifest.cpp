#include "plugin_host/plugin_manifest.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

namespace affmap::plugin_host_detail {

namespace {

using nlohmann::json;

bool ReadText(const std::string& path, std::string* text_out) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return false;
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) return false;
  *text_out = text.str();
  return true;
}

// Copies the string field key into *value_out when present; "" or why it is unusable.
std::string ReadStringField(const json& object, const char* key, std::string* value_out) {
  auto it = object.find(key);
  if (it == object.end()) return "";
  if (!it->is_string()) return std::string("field \"") + key + "\" is not a string";
  *value_out = it->get<std::string>();
  return "";
}

std::string ReadFields(const json& object, PluginManifest* manifest) {
  struct Field {
    const char* key;
    std::string* value;
  };
  const Field fields[] = {{"name", &manifest->name},       {"kind", &manifest->kind},
                          {"version", &manifest->version}, {"abi", &manifest->abi},
                          {"library", &manifest->library}, {"description", &manifest->description}};
  for (const Field& field : fields) {
    std::string error = ReadStringField(object, field.key, field.value);
    if (!error.empty()) return error;
  }
  return "";
}

std::string CheckFields(const PluginManifest& manifest, const std::string& library_file_name) {
  if (!manifest.kind.empty() && manifest.kind != "features" && manifest.kind != "classifier") {
    return "unknown kind \"" + manifest.kind + "\" (expected \"features\" or \"classifier\")";
  }
  if (!manifest.library.empty() && manifest.library != library_file_name) {
    return "it describes library \"" + manifest.library + "\", not \"" + library_file_name + "\"";
  }
  return "";
}

}  // namespace

std::string ReadManifest(const std::string& manifest_path, const std::string& library_file_name,
                         PluginManifest* manifest_out) {
  *manifest_out = PluginManifest();
  std::error_code error;
  if (!std::filesystem::exists(manifest_path, error)) return "";
  PluginManifest& manifest = *manifest_out;
  manifest.present = true;
  std::string prefix = "manifest " + manifest_path + ": ";
  if (!ReadText(manifest_path, &manifest.text)) return prefix + "cannot read the file";
  json root = json::parse(manifest.text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) return prefix + "not valid JSON";
  if (!root.is_object()) return prefix + "not a JSON object";
  std::string field_error = ReadFields(root, &manifest);
  if (field_error.empty()) field_error = CheckFields(manifest, library_file_name);
  return field_error.empty() ? "" : prefix + field_error;
}

}  // namespace affmap::plugin_host_detail
