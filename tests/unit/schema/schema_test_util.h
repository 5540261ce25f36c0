// Helpers shared by the schema tests: the embedded set, expectations on messages, and files.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "schema/json_schema.h"

namespace affmap::schema_test {

using nlohmann::json;

/// The source tree's schemas/ folder.
inline std::filesystem::path SchemaDir() {
  return std::filesystem::path(AFFMAP_SOURCE_DIR) / "schemas";
}

/// A whole file as text ("" when it cannot be read).
inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Validates against the embedded set; root_path names the value in messages.
inline Status Check(const std::string& schema, const json& value,
                    const std::string& root_path = "") {
  return SchemaSet::Embedded().Validate(schema, value, root_path);
}

/// Passes when `status` is kInvalidArgument and its message starts with `prefix`.
inline ::testing::AssertionResult FailsWith(const Status& status, const std::string& prefix) {
  if (status.ok()) return ::testing::AssertionFailure() << "passed, expected \"" << prefix << "\"";
  if (status.code() != ErrorCode::kInvalidArgument) {
    return ::testing::AssertionFailure() << "wrong code: " << status.ToString();
  }
  if (status.message().rfind(prefix, 0) != 0) {
    return ::testing::AssertionFailure()
           << "message \"" << status.message() << "\" does not start with \"" << prefix << "\"";
  }
  return ::testing::AssertionSuccess();
}

/// Passes when `status` is ok, else prints its message.
inline ::testing::AssertionResult Passes(const Status& status) {
  if (status.ok()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << status.ToString();
}

}  // namespace affmap::schema_test
