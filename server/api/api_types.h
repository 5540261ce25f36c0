// Settings and small types of the HTTP layer.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace affmap::api {

/// A role; each includes the ones before it.
enum class Role { kNone = 0, kRead = 1, kWrite = 2, kAdmin = 3 };

/// A configured bearer token.
struct Token {
  std::string token;
  Role role = Role::kRead;
  std::string name;  ///< recorded as the author of labels
};

/// Limits and settings of the HTTP server.
struct ApiConfig {
  std::vector<Token> tokens;             ///< none: open, loopback only
  size_t max_body_bytes = 64u << 20;     ///< request bodies beyond this get 413
  size_t max_header_bytes = 16u << 10;   ///< all header lines together
  size_t max_headers = 64;               ///< header lines
  double request_timeout_s = 30;         ///< read and write timeouts per request
  int listen_backlog = 1024;             ///< pending connections the kernel queues for accept
  int http_threads = 32;                 ///< request threads (each keep-alive connection holds one)
  std::string web_dir;                   ///< the dashboard's files ("" none)
};

/// "read", "write", "admin" ("none" for kNone).
const char* RoleName(Role role);

}  // namespace affmap::api
