// affmapd's configuration: the JSON file (validated against schemas/config.schema.json), then
// the command-line flags over it.
#pragma once

#include <string>
#include <vector>

#include "api/api_types.h"
#include "core/status.h"
#include "service/service_config.h"

namespace affmap::daemon {

/// Everything affmapd needs to start.
struct DaemonConfig {
  std::string host = "127.0.0.1";
  int port = 8080;
  ServiceConfig service;
  api::ApiConfig api;
};

/// Reads `affmapd [--config FILE] [--listen HOST:PORT] [--data-dir DIR] [--plugin-dir DIR]...`;
/// exe_dir is the folder of the executable (for the default plugin and web folders).
Result<DaemonConfig> LoadDaemonConfig(const std::vector<std::string>& args,
                                      const std::string& exe_dir);

/// Ok unless tokens are empty and the host is not a loopback address.
Status CheckExposure(const DaemonConfig& config);

/// "HOST:PORT" (also "[v6]:PORT") into its parts.
Status ParseListen(const std::string& text, std::string* host, int* port);

}  // namespace affmap::daemon
