// The recursive part of validation: objects, arrays, $ref and the combinators.
#include "schema/validator.h"

#include <algorithm>
#include <vector>

namespace affmap::schema_internal {
namespace {

using nlohmann::json;

Outcome Fail(const std::string& path, std::string message) {
  return Problem{path, std::move(message), ErrorCode::kInvalidArgument};
}

Outcome SchemaError(const std::string& path, std::string message) {
  return Problem{path, "schema error: " + std::move(message), ErrorCode::kInternal};
}

/// The number in `schema[keyword]` as a count, or -1 when absent or not a number.
long CountKeyword(const json& schema, const char* keyword) {
  auto it = schema.find(keyword);
  if (it == schema.end() || !it->is_number()) return -1;
  return static_cast<long>(it->get<double>());
}

Outcome CheckItemCount(const json& schema, size_t size, const std::string& path) {
  const long min_items = CountKeyword(schema, "minItems");
  const long max_items = CountKeyword(schema, "maxItems");
  const long count = static_cast<long>(size);
  const std::string got = ", got " + std::to_string(count);
  if (min_items >= 0 && min_items == max_items && count != min_items) {
    return Fail(path, "expected " + std::to_string(min_items) + " items" + got);
  }
  if (min_items >= 0 && count < min_items) {
    return Fail(path, "expected at least " + std::to_string(min_items) + " items" + got);
  }
  if (max_items >= 0 && count > max_items) {
    return Fail(path, "expected at most " + std::to_string(max_items) + " items" + got);
  }
  return std::nullopt;
}

}  // namespace

std::string MemberPath(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string ElementPath(const std::string& path, size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

Outcome Validator::Check(int document, const json& schema, const json& value,
                         const std::string& path, int depth) const {
  if (depth > kMaxSchemaDepth) {
    return SchemaError(path, "schemas nest deeper than " + std::to_string(kMaxSchemaDepth) +
                                 " levels (a $ref cycle?)");
  }
  if (schema.is_boolean()) {
    if (schema.get<bool>()) return std::nullopt;
    return Fail(path, "no value is allowed here");
  }
  if (!schema.is_object()) return SchemaError(path, "a schema must be an object or a boolean");
  if (Outcome problem = CheckType(schema, value, path)) return problem;
  if (Outcome problem = CheckEnumConst(schema, value, path)) return problem;
  if (Outcome problem = CheckNumber(schema, value, path)) return problem;
  if (Outcome problem = CheckString(schema, value, path)) return problem;
  if (value.is_array()) {
    if (Outcome problem = CheckArray(document, schema, value, path, depth)) return problem;
  }
  if (value.is_object()) {
    if (Outcome problem = CheckObject(document, schema, value, path, depth)) return problem;
  }
  if (Outcome problem = CheckRef(document, schema, value, path, depth)) return problem;
  return CheckCombinators(document, schema, value, path, depth);
}

Outcome Validator::CheckArray(int document, const json& schema, const json& value,
                              const std::string& path, int depth) const {
  if (Outcome problem = CheckItemCount(schema, value.size(), path)) return problem;
  size_t first_free = 0;
  auto prefix = schema.find("prefixItems");
  if (prefix != schema.end()) {
    if (!prefix->is_array()) return SchemaError(path, "'prefixItems' must be an array");
    first_free = std::min(prefix->size(), value.size());
    for (size_t i = 0; i < first_free; ++i) {
      if (Outcome problem =
              Check(document, (*prefix)[i], value[i], ElementPath(path, i), depth + 1)) {
        return problem;
      }
    }
  }
  auto items = schema.find("items");
  if (items == schema.end()) return std::nullopt;
  for (size_t i = first_free; i < value.size(); ++i) {
    if (Outcome problem = Check(document, *items, value[i], ElementPath(path, i), depth + 1)) {
      return problem;
    }
  }
  return std::nullopt;
}

Outcome Validator::CheckObject(int document, const json& schema, const json& value,
                               const std::string& path, int depth) const {
  static const json kNoProperties = json::object();
  auto properties_it = schema.find("properties");
  const json& properties = properties_it == schema.end() ? kNoProperties : *properties_it;
  if (!properties.is_object()) return SchemaError(path, "'properties' must be an object");
  // Unknown fields first: a misspelt field explains a "missing" one better than the reverse.
  auto additional = schema.find("additionalProperties");
  if (additional != schema.end()) {
    for (const auto& [key, member] : value.items()) {
      if (properties.contains(key)) continue;
      if (additional->is_boolean() && !additional->get<bool>()) {
        return Fail(path, "unknown field '" + key + "'");
      }
      if (Outcome problem =
              Check(document, *additional, member, MemberPath(path, key), depth + 1)) {
        return problem;
      }
    }
  }
  auto required = schema.find("required");
  if (required != schema.end()) {
    if (!required->is_array()) return SchemaError(path, "'required' must be an array");
    for (const json& name : *required) {
      if (!name.is_string()) return SchemaError(path, "'required' lists a non-string");
      if (!value.contains(name.get<std::string>())) {
        return Fail(path, "missing required field '" + name.get<std::string>() + "'");
      }
    }
  }
  for (const auto& [key, subschema] : properties.items()) {
    auto member = value.find(key);
    if (member == value.end()) continue;
    if (Outcome problem = Check(document, subschema, *member, MemberPath(path, key), depth + 1)) {
      return problem;
    }
  }
  return std::nullopt;
}

Outcome Validator::CheckRef(int document, const json& schema, const json& value,
                            const std::string& path, int depth) const {
  auto ref = schema.find("$ref");
  if (ref == schema.end()) return std::nullopt;
  if (!ref->is_string()) return SchemaError(path, "'$ref' must be a string");
  const std::string& target_ref = ref->get_ref<const std::string&>();
  RefTarget target = ResolveRef(docs_, document, target_ref);
  if (target.schema == nullptr)
    return SchemaError(path, "cannot resolve $ref '" + target_ref + "'");
  return Check(target.document, *target.schema, value, path, depth + 1);
}

Outcome Validator::CheckCombinators(int document, const json& schema, const json& value,
                                    const std::string& path, int depth) const {
  auto all_of = schema.find("allOf");
  if (all_of != schema.end()) {
    if (!all_of->is_array()) return SchemaError(path, "'allOf' must be an array");
    for (const json& subschema : *all_of) {
      if (Outcome problem = Check(document, subschema, value, path, depth + 1)) return problem;
    }
  }
  auto any_of = schema.find("anyOf");
  if (any_of != schema.end()) {
    if (Outcome problem = CheckAlternatives(document, *any_of, false, value, path, depth)) {
      return problem;
    }
  }
  auto one_of = schema.find("oneOf");
  if (one_of != schema.end()) {
    if (Outcome problem = CheckAlternatives(document, *one_of, true, value, path, depth)) {
      return problem;
    }
  }
  auto negated = schema.find("not");
  if (negated != schema.end()) {
    Outcome problem = Check(document, *negated, value, path, depth + 1);
    if (problem && problem->code != ErrorCode::kInvalidArgument) return problem;
    if (!problem) return Fail(path, "must not match " + negated->dump());
  }
  return std::nullopt;
}

Outcome Validator::CheckAlternatives(int document, const json& alternatives, bool exactly_one,
                                     const json& value, const std::string& path, int depth) const {
  const char* keyword = exactly_one ? "oneOf" : "anyOf";
  if (!alternatives.is_array() || alternatives.empty()) {
    return SchemaError(path, std::string("'") + keyword + "' must be a non-empty array");
  }
  std::vector<Problem> problems;
  size_t matched = 0;
  for (const json& alternative : alternatives) {
    Outcome problem = Check(document, alternative, value, path, depth + 1);
    if (!problem) {
      ++matched;
      if (!exactly_one) return std::nullopt;
      continue;
    }
    if (problem->code != ErrorCode::kInvalidArgument) return problem;
    problems.push_back(std::move(*problem));
  }
  if (matched == 1) return std::nullopt;
  if (matched > 1) {
    return Fail(path,
                "must match exactly one of the oneOf schemas, matched " + std::to_string(matched));
  }
  // None matched: the alternative that got furthest into the value explains it best, else
  // the only one whose type fits the value.
  auto deepest = std::max_element(
      problems.begin(), problems.end(),
      [](const Problem& a, const Problem& b) { return a.path.size() < b.path.size(); });
  if (deepest->path.size() > path.size()) return *deepest;
  auto type_fits = [](const Problem& problem) { return !problem.type_mismatch; };
  if (std::count_if(problems.begin(), problems.end(), type_fits) == 1) {
    return *std::find_if(problems.begin(), problems.end(), type_fits);
  }
  std::string reasons;
  for (const Problem& problem : problems) {
    reasons += (reasons.empty() ? "" : "; ") + problem.message;
  }
  return Fail(path, std::string("matches none of the ") + keyword + " schemas (" + reasons + ")");
}

}  // namespace affmap::schema_internal
