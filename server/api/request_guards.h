// Checks made on every request before routing and before its body is read, against the known
// weaknesses of cpp-httplib 0.11.4: chunked bodies with no bound, unbounded header sizes,
// percent-decoded header values carrying CR/LF, and a client-sent REMOTE_ADDR header.
#pragma once

#include <string>

#include <httplib.h>

#include "api/api_types.h"

namespace affmap::api {

/// 0 when the request may go on; else the HTTP status to refuse it with, and why.
struct GuardVerdict {
  int http_status = 0;
  std::string message;
};

/// The checks: header count and total size (413), CR, LF or NUL in a header value (400), more
/// than one REMOTE_ADDR/REMOTE_PORT header (the library adds one; a second came from the client:
/// 400), Transfer-Encoding (411: a Content-Length is required), Content-Length beyond the body
/// limit (413) or not a number (400), "..", NUL or a backslash in the path (400).
GuardVerdict CheckRequest(const httplib::Request& req, const ApiConfig& config);

}  // namespace affmap::api
