// Private: the schemas/*.json texts the build embeds (see embed_schemas.cmake).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace affmap::schema_internal {

/// (file name, text) of every schemas/*.json, sorted by file name.
const std::vector<std::pair<std::string, std::string>>& EmbeddedSchemaTexts();

}  // namespace affmap::schema_internal
