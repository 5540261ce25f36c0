// HTTP helpers of the integration tests: JSON bodies checked against the schemas in schemas/,
// the one error shape, scan uploads as multipart/form-data, and a raw socket for requests a
// well-behaved client would never send.
#pragma once

#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <string>

namespace affmap::itest {

using nlohmann::json;

/// The body as JSON (a discarded value when it does not parse or there is no response).
json BodyJson(const httplib::Result& res);
/// "no response (error N)" or "status S: <body, shortened>", for failure messages.
std::string Describe(const httplib::Result& res);

/// The response has this status, a JSON body that validates against schema (a file name as in
/// schemas/, optionally with a "#/$defs/X" fragment; "" skips validation).
::testing::AssertionResult IsJson(const httplib::Result& res, int status,
                                  const std::string& schema);
/// The response has this status and the error body {"error": {"code", "message"}} with code.
::testing::AssertionResult IsError(const httplib::Result& res, int status, const std::string& code);
/// As IsError, with any of the statuses; the code must be the one of the status it got.
::testing::AssertionResult IsErrorAmong(const httplib::Result& res,
                                        std::initializer_list<int> statuses);
/// The error code the API uses for an HTTP status ("" unknown).
std::string ErrorCodeForStatus(int status);
/// Validates a value against a schema; the problem in the failure message.
::testing::AssertionResult MatchesSchema(const json& value, const std::string& schema);

/// Authorization: Bearer token ("" no header).
httplib::Headers Bearer(const std::string& token);

/// POST /v1/maps/{map}/scans with parts cloud (the bytes) and meta (the text as given).
httplib::Result UploadScanText(httplib::Client& client, const std::string& map,
                               const std::string& cloud, const std::string& meta_text,
                               const httplib::Headers& headers = {});
/// As UploadScanText with meta as JSON.
httplib::Result UploadScan(httplib::Client& client, const std::string& map,
                           const std::string& cloud, const json& meta,
                           const httplib::Headers& headers = {});

/// Waits until GET /v1/maps/{map} reports octree_pending_scans 0 (octree insertion runs after an
/// upload is answered), for up to timeout_s; fails with the last answer.
::testing::AssertionResult WaitForOctree(httplib::Client& client, const std::string& map,
                                         double timeout_s = 30);

/// A response read from a raw socket: status 0 when none came.
struct RawResponse {
  int status = 0;
  std::string head;  ///< status line and headers
  std::string body;
};
/// Connects to 127.0.0.1:port, sends the bytes as they are (keeping the connection open),
/// and reads one response (headers, then Content-Length bytes) for up to timeout_s.
RawResponse RawExchange(int port, const std::string& bytes, double timeout_s = 20);

/// True when a path exists and is a regular file.
bool FileExists(const std::string& path);
/// The file's bytes ("" when it cannot be read).
std::string ReadFile(const std::string& path);

}  // namespace affmap::itest
