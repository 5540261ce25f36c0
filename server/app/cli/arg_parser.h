// A small parser for `--flag value...` command lines.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "core/status.h"

namespace affmap::cli {

/// Flags and their values: `--scenes a b --out m` gives scenes -> [a, b], out -> [m].
class ParsedArgs {
 public:
  /// Parses args; every flag must be in `known` (names without dashes). Values that come before
  /// any flag are positional.
  static Result<ParsedArgs> Parse(const Args& args, const std::vector<std::string>& known);
  bool has(const std::string& flag) const { return values_.count(flag) > 0; }
  /// The single value of a flag, or nothing when absent.
  std::optional<std::string> value(const std::string& flag) const;
  /// All values of a flag (empty when absent).
  std::vector<std::string> values(const std::string& flag) const;
  const std::vector<std::string>& positional() const { return positional_; }
  /// An integer flag's value, or fallback when absent; an error when not an integer.
  Result<long long> integer(const std::string& flag, long long fallback) const;

 private:
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

/// Prints "affmap <command>: message" and the usage line to stderr; returns exit code 2.
int UsageError(const std::string& command, const std::string& message, const std::string& usage);
/// Prints "affmap <command>: <status>" to stderr; returns exit code 1.
int Failure(const std::string& command, const Status& status);

}  // namespace affmap::cli
