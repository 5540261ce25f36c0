// Fuzz target: the checks every request meets before its route runs (CheckRequest), then the
// strict query parameter parsers and path checks the routes use. The request is built from the
// bytes with FuzzedDataProvider: the target (path and query string, split and decoded as
// cpp-httplib does), then header names and values, then a body.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>

#include "api/query_params.h"
#include "api/request_guards.h"
#include "api/route_helpers.h"
#include "fuzz_entry.h"

namespace {

using namespace affmap;
using namespace affmap::api;

/// The request as httplib's parser leaves it: decoded path, parsed query, the headers sent
/// plus the REMOTE_ADDR/REMOTE_PORT pair the library adds.
httplib::Request BuildRequest(FuzzedDataProvider& input) {
  httplib::Request req;
  req.method = input.ConsumeBool() ? "GET" : "POST";
  const std::string target = input.ConsumeRandomLengthString(4096);
  const size_t question = target.find('?');
  req.target = target;
  req.path = httplib::detail::decode_url(target.substr(0, question), false);
  if (question != std::string::npos) {
    httplib::detail::parse_query_text(target.substr(question + 1), req.params);
  }
  req.headers.emplace("REMOTE_ADDR", "127.0.0.1");
  req.headers.emplace("REMOTE_PORT", "40000");
  const size_t header_count = input.ConsumeIntegralInRange<size_t>(0, 80);
  for (size_t i = 0; i < header_count && input.remaining_bytes() > 0; ++i) {
    std::string name = input.ConsumeRandomLengthString(256);
    std::string value = input.ConsumeRandomLengthString(20000);
    req.headers.emplace(std::move(name), std::move(value));
  }
  req.body = input.ConsumeRemainingBytesAsString();
  return req;
}

/// The path's segments, as the routes' regular expressions ([^/]+) capture them.
std::vector<std::string> PathSegments(const std::string& path) {
  std::vector<std::string> segments;
  size_t start = 0;
  while (start <= path.size()) {
    const size_t slash = std::min(path.find('/', start), path.size());
    if (slash > start) segments.push_back(path.substr(start, slash - start));
    start = slash + 1;
  }
  return segments;
}

void CheckInt(const httplib::Request& req, const char* name, int64_t min, int64_t max) {
  auto value = IntParam(req, name, min, min, max);
  if (value.ok()) FUZZ_CHECK(*value >= min && *value <= max);
}

void CheckNumbers(const httplib::Request& req) {
  auto min_p = NumberParam(req, "min_p", 0, 1);
  if (min_p.ok() && *min_p) FUZZ_CHECK(**min_p >= 0 && **min_p <= 1);
  for (auto [name, count] : {std::pair{"bbox", size_t{6}}, std::pair{"robot_pose", size_t{3}}}) {
    auto list = NumberListParam(req, name, count);
    if (!list.ok() || !*list) continue;
    FUZZ_CHECK((*list)->size() == count);
    for (double v : **list) FUZZ_CHECK(std::isfinite(v));
  }
  if (auto text = TextParam(req, "affordance")) {
    if (auto number = ParseNumber(*text)) FUZZ_CHECK(std::isfinite(*number));
  }
}

void CheckPath(const std::string& path) {
  for (const std::string& segment : PathSegments(path)) {
    const Status name = CheckMapName(segment);
    FUZZ_CHECK(!name.ok() || (segment.size() <= 64 && segment.find("..") == std::string::npos));
    auto id = PathId(segment, "scan");
    if (id.ok())
      FUZZ_CHECK(*id > 0);
    else
      FUZZ_CHECK(id.status().code() == ErrorCode::kNotFound);
  }
}

int FuzzQueryParams(const uint8_t* data, size_t size) {
  FuzzedDataProvider input(data, size);
  const httplib::Request req = BuildRequest(input);
  const GuardVerdict verdict = CheckRequest(req, ApiConfig{});
  FUZZ_CHECK(verdict.http_status == 0 || (verdict.http_status >= 400 && verdict.http_status < 500));
  FUZZ_CHECK((verdict.http_status == 0) == verdict.message.empty());
  const Status params =
      CheckParams(req, {"scan", "affordance", "min_p", "bbox", "limit", "offset", "robot_pose"});
  FUZZ_CHECK(params.ok() || params.code() == ErrorCode::kInvalidArgument);
  CheckInt(req, "scan", 1, INT64_MAX);
  CheckInt(req, "limit", 1, 1000);
  CheckInt(req, "offset", 0, 1'000'000'000);
  CheckInt(req, "max_points", 0, 100'000'000);
  CheckNumbers(req);
  CheckPath(req.path);
  auto body = ReadJsonBody(req, "map_put.schema.json");
  if (body.ok()) FUZZ_CHECK(body->is_object());
  return 0;
}

}  // namespace

AFFMAP_FUZZ_TARGET("fuzz_query_params", FuzzQueryParams);
