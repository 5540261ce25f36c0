// The one error shape of the API, and how a Status becomes an HTTP answer.
#pragma once

#include <string>

#include <httplib.h>

#include "core/status.h"

namespace affmap::api {

/// HTTP status for an error code (kInvalidArgument 400, kNotFound 404, ...).
int HttpStatusOf(ErrorCode code);
/// The API's code name for an HTTP status ("bad_request", "not_found", ...).
const char* ApiCodeOf(int http_status);

/// Writes {"error": {"code", "message"}} with the status (and Retry-After for 503).
void WriteError(httplib::Response& res, int http_status, const std::string& message);
/// WriteError for a failed Status.
void WriteStatus(httplib::Response& res, const Status& status);
/// Writes a JSON body with a status.
void WriteJson(httplib::Response& res, int http_status, const std::string& json_text);

}  // namespace affmap::api
