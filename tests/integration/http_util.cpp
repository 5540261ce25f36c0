#include "http_util.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "schema/json_schema.h"

namespace affmap::itest {
namespace {

constexpr size_t kShownBodyBytes = 600;

std::string Shorten(const std::string& text) {
  if (text.size() <= kShownBodyBytes) return text;
  return text.substr(0, kShownBodyBytes) + "... (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace

json BodyJson(const httplib::Result& res) {
  if (!res) return json(json::value_t::discarded);
  return json::parse(res->body, nullptr, false);
}

std::string Describe(const httplib::Result& res) {
  if (!res)
    return "no response (httplib error " + std::to_string(static_cast<int>(res.error())) + ")";
  return "status " + std::to_string(res->status) + ": " + Shorten(res->body);
}

::testing::AssertionResult MatchesSchema(const json& value, const std::string& schema) {
  const Status valid = SchemaSet::Embedded().Validate(schema, value);
  if (valid.ok()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "does not match " << schema << ": " << valid.message()
                                       << "\n  value: " << Shorten(value.dump());
}

::testing::AssertionResult IsJson(const httplib::Result& res, int status,
                                  const std::string& schema) {
  if (!res || res->status != status) {
    return ::testing::AssertionFailure() << "expected " << status << ", got " << Describe(res);
  }
  const json body = BodyJson(res);
  if (body.is_discarded()) return ::testing::AssertionFailure() << "not JSON: " << Describe(res);
  const std::string type = res->get_header_value("Content-Type");
  if (type.rfind("application/json", 0) != 0) {
    return ::testing::AssertionFailure() << "Content-Type is '" << type << "'";
  }
  if (schema.empty()) return ::testing::AssertionSuccess();
  return MatchesSchema(body, schema);
}

std::string ErrorCodeForStatus(int status) {
  switch (status) {
    case 400:
      return "bad_request";
    case 401:
      return "unauthorized";
    case 403:
      return "forbidden";
    case 404:
      return "not_found";
    case 405:
      return "method_not_allowed";
    case 409:
      return "conflict";
    case 411:
      return "length_required";
    case 413:
      return "payload_too_large";
    case 415:
      return "unsupported_media_type";
    case 422:
      return "invalid_value";
    case 503:
      return "busy";
    case 507:
      return "insufficient_storage";
    case 500:
      return "internal";
    default:
      return "";
  }
}

::testing::AssertionResult IsError(const httplib::Result& res, int status,
                                   const std::string& code) {
  auto shaped = IsJson(res, status, "common.schema.json#/$defs/error");
  if (!shaped) return shaped;
  const json body = BodyJson(res);
  if (body["error"]["code"] != code) {
    return ::testing::AssertionFailure() << "expected code " << code << ", got " << Describe(res);
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult IsErrorAmong(const httplib::Result& res,
                                        std::initializer_list<int> statuses) {
  std::string wanted;
  for (int status : statuses) {
    wanted += ' ';
    wanted += std::to_string(status);
    if (res && res->status == status) {
      if (status == 411) return IsJson(res, status, "common.schema.json#/$defs/error");
      return IsError(res, status, ErrorCodeForStatus(status));
    }
  }
  return ::testing::AssertionFailure() << "expected one of" << wanted << ", got " << Describe(res);
}

httplib::Headers Bearer(const std::string& token) {
  if (token.empty()) return {};
  return {{"Authorization", "Bearer " + token}};
}

httplib::Result UploadScanText(httplib::Client& client, const std::string& map,
                               const std::string& cloud, const std::string& meta_text,
                               const httplib::Headers& headers) {
  httplib::MultipartFormDataItems items = {
      {"cloud", cloud, "cloud.pcd", "application/octet-stream"},
      {"meta", meta_text, "", "application/json"},
  };
  return client.Post(("/v1/maps/" + map + "/scans").c_str(), headers, items);
}

httplib::Result UploadScan(httplib::Client& client, const std::string& map,
                           const std::string& cloud, const json& meta,
                           const httplib::Headers& headers) {
  return UploadScanText(client, map, cloud, meta.dump(), headers);
}

::testing::AssertionResult WaitForOctree(httplib::Client& client, const std::string& map,
                                         double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000));
  while (true) {
    auto res = client.Get(("/v1/maps/" + map).c_str());
    const json body = BodyJson(res);
    if (body.is_object() && body.value("octree_pending_scans", -1) == 0) {
      return ::testing::AssertionSuccess();
    }
    if (std::chrono::steady_clock::now() > deadline) {
      return ::testing::AssertionFailure() << "octree of map " << map << " not caught up after "
                                           << timeout_s << " s: " << Describe(res);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

RawResponse RawExchange(int port, const std::string& bytes, double timeout_s) {
  RawResponse out;
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return out;
  timeval tv{static_cast<time_t>(timeout_s), 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    return out;
  }
  for (size_t sent = 0; sent < bytes.size();) {
    const ssize_t n = send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may answer and close before reading everything
    sent += static_cast<size_t>(n);
  }
  std::string received;
  size_t head_end = std::string::npos;
  size_t body_length = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  char buffer[8192];
  while (std::chrono::steady_clock::now() < deadline) {
    const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    received.append(buffer, static_cast<size_t>(n));
    if (head_end == std::string::npos) {
      head_end = received.find("\r\n\r\n");
      if (head_end != std::string::npos) {
        std::string lower = received.substr(0, head_end);
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        const size_t at = lower.find("\r\ncontent-length:");
        if (at != std::string::npos) body_length = std::stoul(lower.substr(at + 17));
      }
    }
    if (head_end != std::string::npos && received.size() >= head_end + 4 + body_length) break;
  }
  close(fd);
  if (head_end == std::string::npos) {
    out.head = received;
    return out;
  }
  out.head = received.substr(0, head_end);
  out.body = received.substr(head_end + 4);
  if (out.head.rfind("HTTP/1.", 0) == 0 && out.head.size() > 12) {
    out.status = std::atoi(out.head.substr(9, 3).c_str());
  }
  return out;
}

bool FileExists(const std::string& path) {
  std::error_code ignored;
  return std::filesystem::is_regular_file(path, ignored);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace affmap::itest
