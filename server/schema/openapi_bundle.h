// Private: turning schemas/openapi.json, whose $refs point at the schema files, into one
// self-contained document.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "schema/schema_refs.h"

namespace affmap::schema_internal {

/// `openapi` with every schema of `schemas` copied under components.schemas and every $ref
/// rewritten to point there: a file's root becomes components.schemas.<file stem> ("scan_meta"
/// for scan_meta.schema.json), each of its $defs components.schemas.<name> (or
/// <stem>_<name> when the name is taken). The copies lose $schema, $id and $defs, so that
/// references inside them resolve against the OpenAPI document. References the set cannot
/// resolve are left as they are.
nlohmann::json BundleOpenApi(const nlohmann::json& openapi, const SchemaDocs& schemas);

/// Every "$ref" of `document` that is not a local JSON pointer ("#/...") resolving inside it.
std::vector<std::string> UnresolvedLocalRefs(const nlohmann::json& document);

}  // namespace affmap::schema_internal
