// Wall-clock time as the store and the API write it.
#pragma once

#include <string>

namespace affmap::store {

/// The current UTC time in RFC 3339 with milliseconds, e.g. "2026-12-12T01:02:03.456Z".
std::string NowRfc3339();

}  // namespace affmap::store
