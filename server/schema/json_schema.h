// JSON Schema (draft 2020-12 subset) validation against the schemas in schemas/, which the
// build embeds into the binary, and the OpenAPI 3.1 document that collects them.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/status.h"

namespace affmap {

/// A set of schemas addressed by their file name (e.g. "config.schema.json") or $id.
/// Supported keywords: type (incl. "integer" and type arrays), properties, required,
/// additionalProperties (bool or schema), items, prefixItems, minItems, maxItems, enum, const,
/// minimum, maximum, exclusiveMinimum, exclusiveMaximum, minLength, maxLength, pattern,
/// oneOf, anyOf, allOf, not, $ref (local "#/$defs/..." and "other.schema.json#/$defs/...",
/// also by $id), boolean schemas. Unknown keywords (format, description, ...) are ignored, as
/// the standard says. Strings over 4096 bytes fail a pattern rather than being matched.
class SchemaSet {
 public:
  /// The schemas embedded at build time (every schemas/*.schema.json).
  static const SchemaSet& Embedded();
  /// A set from (file name, schema text) pairs; kInvalidArgument when a text does not parse,
  /// is not a schema (an object or a boolean) or a name repeats.
  static Result<SchemaSet> FromTexts(const std::vector<std::pair<std::string, std::string>>& texts);

  /// Ok, or kInvalidArgument with the first problem, naming the JSON path
  /// (e.g. "sensor_pose.q: expected 4 items, got 3"; "(root): ..." for the value itself).
  /// schema_name is a file name or $id, optionally with a JSON pointer fragment
  /// ("common.schema.json#/$defs/Segment"). kNotFound for an unknown schema, kInternal for a
  /// broken one (an unresolvable $ref, a $ref cycle).
  Status Validate(const std::string& schema_name, const nlohmann::json& value) const;
  /// As above, with root_path naming the value in messages ("meta" gives
  /// "meta.sensor_pose.q: expected 4 items, got 3" and "meta: ..." for the value itself).
  Status Validate(const std::string& schema_name, const nlohmann::json& value,
                  const std::string& root_path) const;
  /// Names of all schemas in the set, sorted.
  std::vector<std::string> Names() const;
  /// The parsed schema (a name as for Validate, fragment allowed), or nullptr.
  const nlohmann::json* Find(const std::string& schema_name) const;

 private:
  std::vector<std::pair<std::string, nlohmann::json>> schemas_;
};

/// The OpenAPI 3.1 document (schemas/openapi.json, embedded), self-contained: every schema
/// file is copied under components.schemas (its root by file stem, e.g. "scan_meta", and its
/// $defs by name, e.g. "Segment") and every $ref points inside the document.
const nlohmann::json& OpenApiDocument();

}  // namespace affmap
