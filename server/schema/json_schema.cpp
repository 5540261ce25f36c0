#include "schema/json_schema.h"

#include <algorithm>

#include "schema/embedded_schemas.h"
#include "schema/schema_refs.h"
#include "schema/validator.h"

namespace affmap {
namespace {

using nlohmann::json;

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The path as messages show it: prefixed by root_path, "(root)" for the value itself.
std::string DisplayPath(const std::string& root_path, const std::string& path) {
  if (root_path.empty()) return path.empty() ? "(root)" : path;
  if (path.empty()) return root_path;
  return path[0] == '[' ? root_path + path : root_path + "." + path;
}

}  // namespace

const SchemaSet& SchemaSet::Embedded() {
  static const SchemaSet kEmbedded = [] {
    std::vector<std::pair<std::string, std::string>> texts;
    for (const auto& [name, text] : schema_internal::EmbeddedSchemaTexts()) {
      if (EndsWith(name, ".schema.json")) texts.emplace_back(name, text);
    }
    Result<SchemaSet> set = FromTexts(texts);
    // The texts are checked by the unit tests; a broken one leaves the set empty, so every
    // Validate answers kNotFound instead of the process dying.
    return set.ok() ? std::move(set).value() : SchemaSet();
  }();
  return kEmbedded;
}

Result<SchemaSet> SchemaSet::FromTexts(
    const std::vector<std::pair<std::string, std::string>>& texts) {
  SchemaSet set;
  for (const auto& [name, text] : texts) {
    const std::string& key = name;  // clang before 16 cannot capture a structured binding
    auto same_name = [&key](const auto& entry) { return entry.first == key; };
    if (std::any_of(set.schemas_.begin(), set.schemas_.end(), same_name)) {
      return Status(ErrorCode::kInvalidArgument, name + ": the name repeats");
    }
    json schema;
    try {
      schema = json::parse(text);
    } catch (const json::parse_error& error) {
      return Status(ErrorCode::kInvalidArgument, name + ": not valid JSON: " + error.what());
    }
    if (!schema.is_object() && !schema.is_boolean()) {
      return Status(ErrorCode::kInvalidArgument,
                    name + ": a schema must be an object or a boolean");
    }
    set.schemas_.emplace_back(name, std::move(schema));
  }
  return set;
}

Status SchemaSet::Validate(const std::string& schema_name, const json& value) const {
  return Validate(schema_name, value, "");
}

Status SchemaSet::Validate(const std::string& schema_name, const json& value,
                           const std::string& root_path) const {
  schema_internal::RefTarget target = schema_internal::ResolveRef(schemas_, -1, schema_name);
  if (target.schema == nullptr) {
    return Status(ErrorCode::kNotFound, "no schema named '" + schema_name + "'");
  }
  schema_internal::Validator validator(schemas_);
  schema_internal::Outcome problem = validator.Check(target.document, *target.schema, value, "", 0);
  if (!problem) return Status::Ok();
  return Status(problem->code, DisplayPath(root_path, problem->path) + ": " + problem->message);
}

std::vector<std::string> SchemaSet::Names() const {
  std::vector<std::string> names;
  for (const auto& entry : schemas_) names.push_back(entry.first);
  std::sort(names.begin(), names.end());
  return names;
}

const json* SchemaSet::Find(const std::string& schema_name) const {
  return schema_internal::ResolveRef(schemas_, -1, schema_name).schema;
}

}  // namespace affmap
