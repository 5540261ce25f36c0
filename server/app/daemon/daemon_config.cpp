#include "app/daemon/daemon_config.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "schema/json_schema.h"

namespace affmap::daemon {
namespace {

using nlohmann::json;

Status ApplyLimits(const json& limits, DaemonConfig& config) {
  config.api.max_body_bytes = limits.value("max_body_bytes", config.api.max_body_bytes);
  config.api.max_header_bytes = limits.value("max_header_bytes", config.api.max_header_bytes);
  config.api.request_timeout_s = limits.value("request_timeout_s", config.api.request_timeout_s);
  config.api.http_threads = limits.value("http_threads", config.api.http_threads);
  config.api.listen_backlog = limits.value("listen_backlog", config.api.listen_backlog);
  config.service.decode.max_points =
      limits.value("max_points_per_scan", config.service.decode.max_points);
  config.service.decode.max_bytes = config.api.max_body_bytes;
  config.service.upload_workers = limits.value("upload_workers", config.service.upload_workers);
  config.service.upload_queue = limits.value("upload_queue", config.service.upload_queue);
  return Status::Ok();
}

Status ApplyTokens(const json& tokens, DaemonConfig& config) {
  for (const json& entry : tokens) {
    api::Token token;
    token.token = entry.at("token").get<std::string>();
    token.name = entry.value("name", std::string());
    const std::string role = entry.value("role", std::string("read"));
    token.role = role == "admin" ? api::Role::kAdmin
                 : role == "write" ? api::Role::kWrite
                                   : api::Role::kRead;
    config.api.tokens.push_back(token);
  }
  return Status::Ok();
}

Status ApplyFile(const std::string& path, DaemonConfig& config) {
  std::ifstream in(path);
  if (!in) return Status(ErrorCode::kNotFound, "cannot read config file " + path);
  std::stringstream text;
  text << in.rdbuf();
  json file = json::parse(text.str(), nullptr, false);
  if (file.is_discarded()) return Status(ErrorCode::kInvalidArgument, path + " is not valid JSON");
  if (Status valid = SchemaSet::Embedded().Validate("config.schema.json", file); !valid.ok()) {
    return Status(valid.code(), path + ": " + valid.message());
  }
  if (file.contains("listen")) {
    if (Status s = ParseListen(file["listen"], &config.host, &config.port); !s.ok()) return s;
  }
  config.service.data_dir = file.value("data_dir", config.service.data_dir);
  if (file.contains("plugin_dirs")) {
    config.service.plugin_dirs = file["plugin_dirs"].get<std::vector<std::string>>();
  }
  config.service.model = file.value("model", config.service.model);
  config.api.web_dir = file.value("web_dir", config.api.web_dir);
  if (file.contains("tokens")) ApplyTokens(file["tokens"], config);
  if (file.contains("limits")) ApplyLimits(file["limits"], config);
  if (file.contains("map")) {
    config.service.map.resolution_m = file["map"].value("resolution_m", config.service.map.resolution_m);
    config.service.map.max_range_m = file["map"].value("max_range_m", config.service.map.max_range_m);
  }
  if (file.contains("entropy_form")) {
    auto form = ParseEntropyForm(file["entropy_form"].get<std::string>());
    if (!form.ok()) return form.status();
    config.service.entropy_form = *form;
  }
  if (file.contains("merge")) {
    config.service.merge.proximity_m = file["merge"].value("proximity_m", config.service.merge.proximity_m);
    config.service.merge.similarity = file["merge"].value("similarity", config.service.merge.similarity);
  }
  if (file.contains("pipeline")) {
    auto pipeline = PipelineConfigFromJson(file["pipeline"]);
    if (!pipeline.ok()) return Status(pipeline.status().code(), "pipeline: " + pipeline.status().message());
    config.service.pipeline = *pipeline;
  }
  return Status::Ok();
}

/// The first existing folder of the candidates ("" when none).
std::string FirstExisting(const std::vector<std::filesystem::path>& candidates) {
  for (const auto& path : candidates) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) return path.lexically_normal().string();
  }
  return "";
}

}  // namespace

Status ParseListen(const std::string& text, std::string* host, int* port) {
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    return Status(ErrorCode::kInvalidArgument, "listen must be HOST:PORT, got '" + text + "'");
  }
  std::string h = text.substr(0, colon);
  if (h.size() > 2 && h.front() == '[' && h.back() == ']') h = h.substr(1, h.size() - 2);
  const std::string p = text.substr(colon + 1);
  int value = 0;
  auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), value);
  if (p.empty() || ec != std::errc() || ptr != p.data() + p.size() || value < 0 || value > 65535) {
    return Status(ErrorCode::kInvalidArgument, "listen port must be 0..65535, got '" + p + "'");
  }
  *host = h;
  *port = value;
  return Status::Ok();
}

Result<DaemonConfig> LoadDaemonConfig(const std::vector<std::string>& args,
                                      const std::string& exe_dir) {
  DaemonConfig config;
  const std::filesystem::path exe(exe_dir);
  const std::string default_plugins =
      FirstExisting({exe / "../plugins", exe / "../lib/affmap/plugins", "/usr/lib/affmap/plugins"});
  if (!default_plugins.empty()) config.service.plugin_dirs = {default_plugins};
  config.api.web_dir = FirstExisting({exe / "../web", exe / "../share/affmap/web"});
  std::string config_file, listen, data_dir;
  std::vector<std::string> plugin_dirs;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (i + 1 >= args.size()) return Status(ErrorCode::kInvalidArgument, flag + " needs a value");
    const std::string& value = args[++i];
    if (flag == "--config") config_file = value;
    else if (flag == "--listen") listen = value;
    else if (flag == "--data-dir") data_dir = value;
    else if (flag == "--plugin-dir") plugin_dirs.push_back(value);
    else return Status(ErrorCode::kInvalidArgument, "unknown flag " + flag);
  }
  if (!config_file.empty()) {
    if (Status s = ApplyFile(config_file, config); !s.ok()) return s;
  }
  if (!listen.empty()) {
    if (Status s = ParseListen(listen, &config.host, &config.port); !s.ok()) return s;
  }
  if (!data_dir.empty()) config.service.data_dir = data_dir;
  if (!plugin_dirs.empty()) config.service.plugin_dirs = plugin_dirs;
  return config;
}

Status CheckExposure(const DaemonConfig& config) {
  const bool loopback = config.host == "127.0.0.1" || config.host == "::1" ||
                        config.host == "localhost" || config.host.rfind("127.", 0) == 0;
  if (config.api.tokens.empty() && !loopback) {
    return Status(ErrorCode::kInvalidValue,
                  "refusing to listen on " + config.host +
                      " with no tokens configured: anyone could upload and delete. Add tokens "
                      "to the config file, or listen on 127.0.0.1 behind a proxy.");
  }
  return Status::Ok();
}

}  // namespace affmap::daemon
