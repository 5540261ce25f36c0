#include "api/http_errors.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace affmap::api {

int HttpStatusOf(ErrorCode code) {
  switch (code) {
    case ErrorCode::kOk: return 200;
    case ErrorCode::kInvalidArgument: return 400;
    case ErrorCode::kInvalidValue: return 422;
    case ErrorCode::kUnsupported: return 415;
    case ErrorCode::kTooLarge: return 413;
    case ErrorCode::kNotFound: return 404;
    case ErrorCode::kConflict: return 409;
    case ErrorCode::kNoSpace: return 507;
    case ErrorCode::kUnavailable: return 503;
    case ErrorCode::kIo: return 500;
    case ErrorCode::kInternal: return 500;
  }
  return 500;
}

const char* ApiCodeOf(int http_status) {
  switch (http_status) {
    case 400: return "bad_request";
    case 401: return "unauthorized";
    case 403: return "forbidden";
    case 404: return "not_found";
    case 405: return "method_not_allowed";
    case 409: return "conflict";
    case 411: return "length_required";
    case 413: return "payload_too_large";
    case 415: return "unsupported_media_type";
    case 422: return "invalid_value";
    case 503: return "busy";
    case 507: return "insufficient_storage";
    default: return "internal";
  }
}

void WriteJson(httplib::Response& res, int http_status, const std::string& json_text) {
  res.status = http_status;
  res.set_content(json_text, "application/json");
}

void WriteError(httplib::Response& res, int http_status, const std::string& message) {
  const nlohmann::json body = {{"error", {{"code", ApiCodeOf(http_status)}, {"message", message}}}};
  if (http_status == 503) res.set_header("Retry-After", "1");
  WriteJson(res, http_status, body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

void WriteStatus(httplib::Response& res, const Status& status) {
  const int http_status = HttpStatusOf(status.code());
  // Store and file-system failures are ours, not the client's: no internals in the answer.
  const bool internal = http_status == 500;
  if (internal) std::fprintf(stderr, "affmapd: internal error: %s\n", status.ToString().c_str());
  WriteError(res, http_status, internal ? "internal error (see the server log)" : status.message());
}

}  // namespace affmap::api
