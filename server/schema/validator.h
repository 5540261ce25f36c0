// Private: the JSON Schema keyword checks behind SchemaSet::Validate.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/status.h"
#include "schema/schema_refs.h"

namespace affmap::schema_internal {

/// The first problem found: where in the value (a JSON path such as "tokens[0].role", "" for
/// the root), what is wrong, and whose fault it is (kInvalidArgument: the value's;
/// kInternal: the schema's, e.g. an unresolvable $ref).
struct Problem {
  std::string path;
  std::string message;
  ErrorCode code = ErrorCode::kInvalidArgument;
  bool type_mismatch = false;  ///< the value is not of the schema's "type"
};

/// No problem, or the first one.
using Outcome = std::optional<Problem>;

/// Schemas nest (through $ref, allOf, items, ...) at most this deep: it stops $ref cycles.
inline constexpr int kMaxSchemaDepth = 64;
/// Strings longer than this are not matched against a pattern (std::regex recurses per
/// character and could exhaust the stack); they fail the pattern instead.
inline constexpr size_t kMaxPatternInputBytes = 4096;

/// The JSON path of a member of the object at `path`.
std::string MemberPath(const std::string& path, const std::string& key);
/// The JSON path of an element of the array at `path`.
std::string ElementPath(const std::string& path, size_t index);

/// Checks values against schemas of a document set. Stateless apart from the set.
class Validator {
 public:
  explicit Validator(const SchemaDocs& docs) : docs_(docs) {}

  /// Checks `value` (at `path`) against `schema`, which belongs to docs[document] (-1: to none,
  /// so local "#..." references fail); depth counts the schemas entered so far.
  Outcome Check(int document, const nlohmann::json& schema, const nlohmann::json& value,
                const std::string& path, int depth) const;

 private:
  Outcome CheckObject(int document, const nlohmann::json& schema, const nlohmann::json& value,
                      const std::string& path, int depth) const;
  Outcome CheckArray(int document, const nlohmann::json& schema, const nlohmann::json& value,
                     const std::string& path, int depth) const;
  Outcome CheckRef(int document, const nlohmann::json& schema, const nlohmann::json& value,
                   const std::string& path, int depth) const;
  Outcome CheckCombinators(int document, const nlohmann::json& schema, const nlohmann::json& value,
                           const std::string& path, int depth) const;
  Outcome CheckAlternatives(int document, const nlohmann::json& alternatives, bool exactly_one,
                            const nlohmann::json& value, const std::string& path, int depth) const;

  const SchemaDocs& docs_;
};

// Keyword checks that need no other schema (validator_keywords.cpp). Each returns the first
// problem of `value` at `path` against the keywords of `schema` it covers.

/// "type" (a name or an array of names; "integer" accepts integral floats).
Outcome CheckType(const nlohmann::json& schema, const nlohmann::json& value,
                  const std::string& path);
/// "enum" and "const".
Outcome CheckEnumConst(const nlohmann::json& schema, const nlohmann::json& value,
                       const std::string& path);
/// "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum" for numbers.
Outcome CheckNumber(const nlohmann::json& schema, const nlohmann::json& value,
                    const std::string& path);
/// "minLength", "maxLength" (in Unicode code points) and "pattern" for strings.
Outcome CheckString(const nlohmann::json& schema, const nlohmann::json& value,
                    const std::string& path);
/// The JSON type name of a value as schemas spell it ("integer" for integral numbers).
std::string JsonTypeName(const nlohmann::json& value);

}  // namespace affmap::schema_internal
