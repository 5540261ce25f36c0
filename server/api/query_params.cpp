#include "api/query_params.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <set>

namespace affmap::api {

Status CheckParams(const httplib::Request& req, std::initializer_list<const char*> allowed) {
  std::set<std::string> seen;
  for (const auto& [name, value] : req.params) {
    bool known = false;
    for (const char* a : allowed) known = known || name == a;
    if (!known) return Status(ErrorCode::kInvalidArgument, "unknown query parameter '" + name + "'");
    if (!seen.insert(name).second) {
      return Status(ErrorCode::kInvalidArgument, "query parameter '" + name + "' repeats");
    }
  }
  return Status::Ok();
}

std::optional<double> ParseNumber(const std::string& text) {
  if (text.empty() || text.size() > 64) return std::nullopt;
  double value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

Result<int64_t> IntParam(const httplib::Request& req, const char* name, int64_t fallback,
                         int64_t min, int64_t max) {
  if (!req.has_param(name)) return fallback;
  const std::string text = req.get_param_value(name);
  int64_t value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || value < min || value > max) {
    return Status(ErrorCode::kInvalidArgument, std::string("query parameter '") + name +
                                                   "' must be an integer from " +
                                                   std::to_string(min) + " to " + std::to_string(max));
  }
  return value;
}

Result<std::optional<double>> NumberParam(const httplib::Request& req, const char* name,
                                          double min, double max) {
  if (!req.has_param(name)) return std::optional<double>();
  auto value = ParseNumber(req.get_param_value(name));
  if (!value || *value < min || *value > max) {
    std::ostringstream message;
    message << "query parameter '" << name << "' must be a number from " << min << " to " << max;
    return Status(ErrorCode::kInvalidArgument, message.str());
  }
  return std::optional<double>(*value);
}

std::optional<std::string> TextParam(const httplib::Request& req, const char* name) {
  if (!req.has_param(name)) return std::nullopt;
  return req.get_param_value(name);
}

Result<std::optional<std::vector<double>>> NumberListParam(const httplib::Request& req,
                                                           const char* name, size_t count) {
  if (!req.has_param(name)) return std::optional<std::vector<double>>();
  const std::string text = req.get_param_value(name);
  std::vector<double> values;
  size_t start = 0;
  bool well_formed = true;
  while (well_formed) {
    const size_t comma = text.find(',', start);
    auto value = ParseNumber(text.substr(start, comma == std::string::npos ? comma : comma - start));
    well_formed = value.has_value();
    if (value) values.push_back(*value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (!well_formed || values.size() != count) {
    return Status(ErrorCode::kInvalidArgument, std::string("query parameter '") + name +
                                                   "' must be " + std::to_string(count) +
                                                   " finite numbers separated by commas");
  }
  return std::optional<std::vector<double>>(values);
}

Result<int64_t> PathId(const std::string& text, const char* kind) {
  int64_t value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || value <= 0) {
    return Status(ErrorCode::kNotFound, std::string(kind) + " '" + text + "' not found");
  }
  return value;
}

}  // namespace affmap::api
