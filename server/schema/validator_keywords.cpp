// The keyword checks that look at one value and one schema only.
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <regex>

#include "schema/validator.h"

namespace affmap::schema_internal {
namespace {

using nlohmann::json;

Outcome Fail(const std::string& path, std::string message) {
  return Problem{path, std::move(message), ErrorCode::kInvalidArgument};
}

Outcome SchemaError(const std::string& path, std::string message) {
  return Problem{path, "schema error: " + std::move(message), ErrorCode::kInternal};
}

bool IsIntegral(const json& value) {
  if (value.is_number_integer()) return true;
  if (!value.is_number_float()) return false;
  double number = value.get<double>();
  return std::isfinite(number) && std::floor(number) == number;
}

bool HasType(const json& value, const std::string& type) {
  if (type == "null") return value.is_null();
  if (type == "boolean") return value.is_boolean();
  if (type == "object") return value.is_object();
  if (type == "array") return value.is_array();
  if (type == "string") return value.is_string();
  if (type == "number") return value.is_number();
  if (type == "integer") return IsIntegral(value);
  return false;
}

/// A number as written in messages: integers without a fraction, others as JSON does.
std::string FormatNumber(const json& number) { return number.dump(); }

/// An enum member as written in messages: strings bare, everything else as JSON.
std::string FormatMember(const json& member) {
  return member.is_string() ? member.get<std::string>() : member.dump();
}

size_t CodePoints(const std::string& text) {
  size_t count = 0;
  for (unsigned char c : text) {
    if ((c & 0xC0) != 0x80) ++count;
  }
  return count;
}

/// The compiled form of a pattern, compiled once per process; nullptr when it does not compile.
std::shared_ptr<const std::regex> CompiledPattern(const std::string& pattern) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const std::regex>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(pattern);
  if (it != cache.end()) return it->second;
  std::shared_ptr<const std::regex> compiled;
  try {
    compiled = std::make_shared<const std::regex>(pattern, std::regex::ECMAScript);
  } catch (const std::regex_error&) {
    compiled = nullptr;
  }
  cache.emplace(pattern, compiled);
  return compiled;
}

Outcome CheckPattern(const json& schema, const std::string& text, const std::string& path) {
  auto pattern = schema.find("pattern");
  if (pattern == schema.end()) return std::nullopt;
  if (!pattern->is_string()) return SchemaError(path, "'pattern' must be a string");
  const std::string& source = pattern->get_ref<const std::string&>();
  std::shared_ptr<const std::regex> regex = CompiledPattern(source);
  if (regex == nullptr) return SchemaError(path, "invalid pattern '" + source + "'");
  if (text.size() > kMaxPatternInputBytes) {
    return Fail(path, "too long to match pattern '" + source + "' (" + std::to_string(text.size()) +
                          " bytes, at most " + std::to_string(kMaxPatternInputBytes) + ")");
  }
  bool matched = false;
  try {
    matched = std::regex_search(text, *regex);
  } catch (const std::regex_error&) {
    return Fail(path, "too complex to match pattern '" + source + "'");
  }
  if (!matched) return Fail(path, "does not match pattern '" + source + "'");
  return std::nullopt;
}

}  // namespace

std::string JsonTypeName(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "integer";
    case json::value_t::number_float:
      return "number";
    case json::value_t::string:
      return "string";
    case json::value_t::array:
      return "array";
    case json::value_t::object:
      return "object";
    default:
      return "binary";
  }
}

namespace {

Outcome TypeMismatch(const std::string& path, const std::string& expected, const json& value) {
  return Problem{path, "expected " + expected + ", got " + JsonTypeName(value),
                 ErrorCode::kInvalidArgument, true};
}

}  // namespace

Outcome CheckType(const json& schema, const json& value, const std::string& path) {
  auto type = schema.find("type");
  if (type == schema.end()) return std::nullopt;
  if (type->is_string()) {
    if (HasType(value, type->get<std::string>())) return std::nullopt;
    return TypeMismatch(path, type->get<std::string>(), value);
  }
  if (!type->is_array()) return SchemaError(path, "'type' must be a string or an array");
  std::string names;
  for (const json& name : *type) {
    if (!name.is_string()) return SchemaError(path, "'type' lists a non-string");
    if (HasType(value, name.get<std::string>())) return std::nullopt;
    names += (names.empty() ? "" : " or ") + name.get<std::string>();
  }
  return TypeMismatch(path, names, value);
}

Outcome CheckEnumConst(const json& schema, const json& value, const std::string& path) {
  auto constant = schema.find("const");
  if (constant != schema.end() && *constant != value) {
    return Fail(path, "must be " + FormatMember(*constant));
  }
  auto members = schema.find("enum");
  if (members == schema.end()) return std::nullopt;
  if (!members->is_array()) return SchemaError(path, "'enum' must be an array");
  std::string listed;
  for (const json& member : *members) {
    if (member == value) return std::nullopt;
    listed += (listed.empty() ? "" : ", ") + FormatMember(member);
  }
  return Fail(path, "must be one of " + listed);
}

Outcome CheckNumber(const json& schema, const json& value, const std::string& path) {
  if (!value.is_number()) return std::nullopt;
  const double number = value.get<double>();
  struct Bound {
    const char* keyword;
    const char* relation;
    bool (*holds)(double value, double bound);
  };
  static const Bound kBounds[] = {
      {"minimum", ">=", [](double v, double b) { return v >= b; }},
      {"maximum", "<=", [](double v, double b) { return v <= b; }},
      {"exclusiveMinimum", ">", [](double v, double b) { return v > b; }},
      {"exclusiveMaximum", "<", [](double v, double b) { return v < b; }},
  };
  for (const Bound& bound : kBounds) {
    auto limit = schema.find(bound.keyword);
    if (limit == schema.end()) continue;
    if (!limit->is_number()) {
      return SchemaError(path, std::string("'") + bound.keyword + "' must be a number");
    }
    if (!bound.holds(number, limit->get<double>())) {
      return Fail(path, std::string("must be ") + bound.relation + " " + FormatNumber(*limit) +
                            ", got " + FormatNumber(value));
    }
  }
  return std::nullopt;
}

Outcome CheckString(const json& schema, const json& value, const std::string& path) {
  if (!value.is_string()) return std::nullopt;
  const std::string& text = value.get_ref<const std::string&>();
  const size_t length = CodePoints(text);
  auto min_length = schema.find("minLength");
  if (min_length != schema.end() && min_length->is_number() &&
      static_cast<double>(length) < min_length->get<double>()) {
    return Fail(path, "must be at least " + FormatNumber(*min_length) + " characters long, got " +
                          std::to_string(length));
  }
  auto max_length = schema.find("maxLength");
  if (max_length != schema.end() && max_length->is_number() &&
      static_cast<double>(length) > max_length->get<double>()) {
    return Fail(path, "must be at most " + FormatNumber(*max_length) + " characters long, got " +
                          std::to_string(length));
  }
  return CheckPattern(schema, text, path);
}

}  // namespace affmap::schema_internal
