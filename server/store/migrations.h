// Numbered schema migrations. PRAGMA user_version holds the number of the last one applied;
// each runs in its own transaction together with the user_version bump.
#pragma once

#include <span>

#include "core/status.h"
#include "store/sqlite_connection.h"

namespace affmap::store::internal {

/// One step of the schema: migration `version` turns schema version-1 into version.
struct Migration {
  int version;
  const char* sql;
};

/// Every migration this build knows, in order (versions 1, 2, ... without gaps).
std::span<const Migration> AllMigrations();

/// Applies the migrations newer than the database's user_version; refuses (kConflict) a
/// database whose user_version is newer than the last migration given. Returns the version.
Result<int> Migrate(Connection& connection, std::span<const Migration> migrations);

}  // namespace affmap::store::internal
