// Small pieces every route file uses: map names, JSON bodies, answering a Result.
#pragma once

#include <string>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "api/http_errors.h"
#include "core/status.h"

namespace affmap::api {

/// The path prefix of every map route; its first match is the map name.
inline const std::string kMapRoute = "/v1/maps/([^/]+)";

/// The map name of a route's first match; false after writing a 400 when it is not valid.
bool MapFromPath(const httplib::Request& req, httplib::Response& res, std::string* map);

/// Ok when name is a valid map name (docs/server-api.md); else kInvalidArgument.
Status CheckMapName(const std::string& name);
/// The request body parsed as a JSON object, checked against a schema of schemas/ when
/// schema_name is not empty. Needs Content-Type application/json (else kUnsupported).
Result<nlohmann::json> ReadJsonBody(const httplib::Request& req, const char* schema_name);
/// Validates a JSON value against a schema of schemas/ (kInvalidArgument naming the field).
Status ValidateAgainst(const char* schema_name, const nlohmann::json& value);

/// Writes the error and returns true when status is not ok.
inline bool Failed(httplib::Response& res, const Status& status) {
  if (status.ok()) return false;
  WriteStatus(res, status);
  return true;
}

}  // namespace affmap::api
