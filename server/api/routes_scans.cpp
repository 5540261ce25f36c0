// Maps and scans: PUT/GET maps, scan upload, list, get, delete, segmentation and cloud.
// Eigen (through the service) must come before httplib.h, whose <resolv.h> defines _res.
#include "api/api_server.h"
#include "api/json_views.h"
#include "api/query_params.h"
#include "api/route_helpers.h"

namespace affmap::api {
namespace {

/// The upload's parts: the cloud bytes and the meta JSON.
Result<UploadRequest> ReadUpload(const httplib::Request& req, const std::string& map) {
  if (!req.is_multipart_form_data()) {
    return Status(ErrorCode::kUnsupported,
                  "a scan upload is multipart/form-data with parts 'cloud' and 'meta'");
  }
  if (!req.has_file("cloud")) return Status(ErrorCode::kInvalidArgument, "the part 'cloud' is missing");
  UploadRequest upload;
  upload.map = map;
  upload.cloud_bytes = req.get_file_value("cloud").content;
  if (req.has_file("meta")) {
    auto meta = nlohmann::json::parse(req.get_file_value("meta").content, nullptr, false);
    if (meta.is_discarded() || !meta.is_object()) {
      return Status(ErrorCode::kInvalidArgument, "the part 'meta' is not a JSON object");
    }
    if (Status valid = ValidateAgainst("scan_meta.schema.json", meta); !valid.ok()) {
      return Status(valid.code(), "meta: " + valid.message());
    }
    upload.meta = std::move(meta);
  }
  return upload;
}

}  // namespace

void ApiServer::RegisterMapRoutes() {
  Route("GET", "/v1/maps", "maps", Role::kRead, [this](const auto& req, auto& res) {
    if (Failed(res, CheckParams(req, {}))) return;
    nlohmann::json maps = nlohmann::json::array();
    for (const MapInfo& map : service_.ListMaps()) maps.push_back(MapJson(map));
    WriteJson(res, 200, nlohmann::json{{"maps", maps}}.dump());
  });
  Route("GET", kMapRoute, "map", Role::kRead, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {}))) return;
    auto info = service_.GetMap(map);
    if (Failed(res, info.status())) return;
    WriteJson(res, 200, MapJson(*info).dump());
  });
  Route("PUT", kMapRoute, "map", Role::kWrite, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map)) return;
    auto body = req.body.empty() ? Result<nlohmann::json>(nlohmann::json::object())
                                 : ReadJsonBody(req, "map_put.schema.json");
    if (Failed(res, body.status())) return;
    std::optional<double> resolution, range;
    if (body->contains("resolution_m")) resolution = (*body)["resolution_m"].template get<double>();
    if (body->contains("max_range_m")) range = (*body)["max_range_m"].template get<double>();
    bool created = false;
    auto info = service_.PutMap(map, resolution, range, &created);
    if (Failed(res, info.status())) return;
    WriteJson(res, created ? 201 : 200, MapJson(*info).dump());
  });
}

void ApiServer::RegisterScanRoutes() {
  Route("POST", kMapRoute + "/scans", "scans", Role::kWrite, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {}))) return;
    auto upload = ReadUpload(req, map);
    if (Failed(res, upload.status())) return;
    auto stored = service_.Upload(std::move(upload).value());
    if (Failed(res, stored.status())) return;
    res.set_header("Location", "/v1/maps/" + map + "/scans/" + std::to_string(stored->id));
    WriteJson(res, 201, UploadJson(*stored).dump());
  });
  Route("GET", kMapRoute + "/scans", "scans", Role::kRead, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {"limit", "offset"}))) return;
    auto limit = IntParam(req, "limit", 100, 1, 1000);
    auto offset = IntParam(req, "offset", 0, 0, 1'000'000'000);
    if (Failed(res, limit.status()) || Failed(res, offset.status())) return;
    int64_t total = 0;
    auto scans = service_.ListScans(map, *limit, *offset, &total);
    if (Failed(res, scans.status())) return;
    nlohmann::json items = nlohmann::json::array();
    for (const auto& scan : *scans) items.push_back(ScanJson(scan));
    WriteJson(res, 200, PageJson("scans", items, total, *limit, *offset).dump());
  });
  Route("GET", kMapRoute + "/scans/([^/]+)", "scan", Role::kRead, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {}))) return;
    auto id = PathId(req.matches[2], "scan");
    if (Failed(res, id.status())) return;
    auto scan = service_.GetScan(map, *id);
    if (Failed(res, scan.status())) return;
    WriteJson(res, 200, ScanJson(*scan).dump());
  });
  Route("DELETE", kMapRoute + "/scans/([^/]+)", "scan", Role::kAdmin, [this](const auto& req, auto& res) {
    std::string map;
    if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {}))) return;
    auto id = PathId(req.matches[2], "scan");
    if (Failed(res, id.status()) || Failed(res, service_.DeleteScan(map, *id))) return;
    WriteJson(res, 200, nlohmann::json{{"deleted", *id}}.dump());
  });
  Route("GET", kMapRoute + "/scans/([^/]+)/segmentation", "scan_segmentation", Role::kRead,
        [this](const auto& req, auto& res) {
          std::string map;
          if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {}))) return;
          auto id = PathId(req.matches[2], "scan");
          if (Failed(res, id.status())) return;
          auto scan = service_.Segmentation(map, *id);
          if (Failed(res, scan.status())) return;
          if (req.get_header_value("Accept").find("application/octet-stream") != std::string::npos) {
            res.status = 200;
            res.set_content(std::string(reinterpret_cast<const char*>(scan->point_segment.data()),
                                        scan->point_segment.size() * sizeof(int32_t)),
                            "application/octet-stream");
            res.set_header("X-Width", std::to_string(scan->width));
            res.set_header("X-Height", std::to_string(scan->height));
            return;
          }
          WriteJson(res, 200,
                    nlohmann::json{{"scan", *id}, {"width", scan->width}, {"height", scan->height},
                                   {"point_segment", scan->point_segment}}
                        .dump());
        });
  Route("GET", kMapRoute + "/scans/([^/]+)/cloud", "scan_cloud", Role::kRead,
        [this](const auto& req, auto& res) {
          std::string map;
          if (!MapFromPath(req, res, &map) || Failed(res, CheckParams(req, {"max_points"}))) return;
          auto id = PathId(req.matches[2], "scan");
          auto max_points = IntParam(req, "max_points", 0, 0, 100'000'000);
          if (Failed(res, id.status()) || Failed(res, max_points.status())) return;
          auto cloud = service_.CloudBinary(map, *id, static_cast<size_t>(*max_points));
          if (Failed(res, cloud.status())) return;
          res.status = 200;
          res.set_content(std::move(cloud).value(), "application/octet-stream");
        });
}

}  // namespace affmap::api
