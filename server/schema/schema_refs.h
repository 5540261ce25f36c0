// Private: finding schema documents and resolving "$ref" strings between them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace affmap::schema_internal {

/// Schema documents as (file name, parsed schema) pairs.
using SchemaDocs = std::vector<std::pair<std::string, nlohmann::json>>;

/// A reference split at its first '#': the document part and the fragment after '#'.
struct RefParts {
  std::string document;  ///< "" for the current document
  std::string fragment;  ///< "" for the document's root, else a JSON pointer ("/$defs/pose")
};

/// Splits "common.schema.json#/$defs/pose" into its document and fragment.
RefParts SplitRef(std::string_view ref);

/// Index of the document named by `name`: its file name, its $id, or a URL or path whose last
/// segment is a file name of the set; -1 when none.
int FindDocument(const SchemaDocs& docs, std::string_view name);

/// The value at a JSON pointer ("" is the root, "/$defs/pose"), with "~0", "~1" and URI
/// percent-escapes decoded; nullptr when it does not exist.
const nlohmann::json* ResolvePointer(const nlohmann::json& root, std::string_view pointer);

/// Where a reference leads: the document it lands in and the schema there.
struct RefTarget {
  int document = -1;                       ///< index into the SchemaDocs; -1 when unresolved
  const nlohmann::json* schema = nullptr;  ///< nullptr when unresolved
};

/// Resolves `ref` as written inside docs[current] (current -1: no document, so the reference
/// must name one). An unresolved reference gives a RefTarget with schema nullptr.
RefTarget ResolveRef(const SchemaDocs& docs, int current, std::string_view ref);

}  // namespace affmap::schema_internal
