// Plugins, health, metrics and the OpenAPI document.
#include <filesystem>
#include <sstream>

// Eigen (through the service) must come before httplib.h, whose <resolv.h> defines _res.
#include "api/api_server.h"
#include "api/query_params.h"
#include "api/route_helpers.h"
#include "schema/json_schema.h"

namespace affmap::api {
namespace {

nlohmann::json NullIfEmpty(const std::string& text) {
  return text.empty() ? nlohmann::json(nullptr) : nlohmann::json(text);
}

/// A plugin; one skipped before its descriptor was read is named after its file.
nlohmann::json PluginJson(const PluginInfo& plugin) {
  const std::string name =
      plugin.name.empty() ? std::filesystem::path(plugin.path).stem().string() : plugin.name;
  return {{"name", name.empty() ? plugin.path : name},
          {"kind", NullIfEmpty(plugin.kind)},
          {"version", plugin.version},
          {"abi", NullIfEmpty(plugin.abi)},
          {"path", plugin.path},
          {"status", plugin.loaded ? "loaded" : "skipped"},
          {"error", plugin.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(plugin.error)},
          {"features", plugin.feature_names}};
}

}  // namespace

std::string ApiServer::MetricsText() const {
  std::ostringstream out;
  out << metrics_.RenderRequests();
  out << "# HELP affmap_scans Scans stored.\n# TYPE affmap_scans gauge\naffmap_scans "
      << service_.TotalScans() << "\n";
  out << "# HELP affmap_segments Segments stored.\n# TYPE affmap_segments gauge\naffmap_segments "
      << service_.TotalSegments() << "\n";
  out << "# HELP affmap_upload_queue_depth Uploads waiting or running.\n"
      << "# TYPE affmap_upload_queue_depth gauge\naffmap_upload_queue_depth "
      << service_.QueueDepth() << "\n";
  out << "# HELP affmap_pipeline_stage_seconds Time spent per pipeline stage.\n"
      << "# TYPE affmap_pipeline_stage_seconds summary\n";
  for (const auto& [stage, total] : service_.StageTotals()) {
    out << "affmap_pipeline_stage_seconds_sum{stage=\"" << stage << "\"} " << total.first / 1000.0
        << "\n";
    out << "affmap_pipeline_stage_seconds_count{stage=\"" << stage << "\"} " << total.second
        << "\n";
  }
  return out.str();
}

void ApiServer::RegisterServiceRoutes() {
  Route("GET", "/v1/plugins", "plugins", Role::kAdmin, [this](const auto& req, auto& res) {
    if (Failed(res, CheckParams(req, {}))) return;
    nlohmann::json items = nlohmann::json::array();
    for (const PluginInfo& plugin : service_.Plugins()) items.push_back(PluginJson(plugin));
    WriteJson(res, 200,
              nlohmann::json{{"plugins", items}, {"warnings", service_.Warnings()}}.dump());
  });
  Route("GET", "/v1/openapi.json", "openapi", Role::kRead,
        [](const auto&, auto& res) { WriteJson(res, 200, OpenApiDocument().dump()); });
  Route("GET", "/healthz", "healthz", Role::kNone, [this](const auto&, auto& res) {
    const double uptime =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    WriteJson(res, service_.draining() ? 503 : 200,
              nlohmann::json{{"status", service_.draining() ? "draining" : "ok"},
                             {"version", AFFMAP_VERSION},
                             {"uptime_s", uptime},
                             {"maps", service_.ListMaps().size()},
                             {"queue_depth", service_.QueueDepth()}}
                  .dump());
  });
  Route("GET", "/metrics", "metrics", Role::kNone, [this](const auto&, auto& res) {
    res.status = 200;
    res.set_content(MetricsText(), "text/plain; version=0.0.4");
  });
}

}  // namespace affmap::api
