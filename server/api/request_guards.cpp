#include "api/request_guards.h"

#include <charconv>

namespace affmap::api {
namespace {

GuardVerdict Refuse(int status, std::string message) { return {status, std::move(message)}; }

bool HasControlCharacter(const std::string& value) {
  return value.find_first_of(std::string("\r\n\0", 3)) != std::string::npos;
}

}  // namespace

GuardVerdict CheckRequest(const httplib::Request& req, const ApiConfig& config) {
  if (req.headers.size() > config.max_headers) {
    return Refuse(413, "too many header lines (at most " + std::to_string(config.max_headers) + ")");
  }
  size_t header_bytes = 0;
  for (const auto& [key, value] : req.headers) {
    header_bytes += key.size() + value.size() + 4;
    if (HasControlCharacter(key) || HasControlCharacter(value)) {
      return Refuse(400, "header " + (HasControlCharacter(key) ? std::string("name") : key) +
                             " carries a CR, LF or NUL character");
    }
  }
  if (header_bytes > config.max_header_bytes) {
    return Refuse(413, "headers are too large (at most " + std::to_string(config.max_header_bytes) +
                           " bytes)");
  }
  if (req.get_header_value_count("REMOTE_ADDR") > 1 || req.get_header_value_count("REMOTE_PORT") > 1) {
    return Refuse(400, "REMOTE_ADDR and REMOTE_PORT are not request headers");
  }
  if (req.has_header("Transfer-Encoding")) {
    return Refuse(411, "chunked or encoded bodies are not accepted: send a Content-Length");
  }
  if (req.has_header("Content-Length")) {
    const std::string text = req.get_header_value("Content-Length");
    uint64_t length = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), length);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() ||
        req.get_header_value_count("Content-Length") > 1) {
      return Refuse(400, "Content-Length must be one number");
    }
    if (length > config.max_body_bytes) {
      return Refuse(413, "the body is larger than " + std::to_string(config.max_body_bytes) +
                             " bytes");
    }
  }
  if (req.path.find("..") != std::string::npos || req.path.find('\\') != std::string::npos ||
      req.path.find('\0') != std::string::npos) {
    return Refuse(400, "the path may not contain '..', '\\' or NUL");
  }
  return {};
}

}  // namespace affmap::api
