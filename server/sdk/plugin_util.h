// Helpers for C++ plugins: write error messages into the caller's buffer.
#pragma once

#include <cstring>
#include <string>

#include "sdk/affmap_plugin.h"

namespace affmap::sdk {

/// Copies message into err (truncated, NUL-terminated) and returns 1, the ABI's failure value.
inline int Fail(affmap_error* err, const std::string& message) {
  if (err != nullptr && err->text != nullptr && err->capacity > 0) {
    size_t length = std::min(message.size(), err->capacity - 1);
    std::memcpy(err->text, message.data(), length);
    err->text[length] = '\0';
  }
  return 1;
}

}  // namespace affmap::sdk
