#include "app/cli/arg_parser.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace affmap::cli {

Result<ParsedArgs> ParsedArgs::Parse(const Args& args, const std::vector<std::string>& known) {
  ParsedArgs parsed;
  std::string current;
  for (const std::string& arg : args) {
    if (arg.rfind("--", 0) == 0) {
      current = arg.substr(2);
      if (std::find(known.begin(), known.end(), current) == known.end()) {
        return Status(ErrorCode::kInvalidArgument, "unknown option " + arg);
      }
      parsed.values_[current];
    } else if (current.empty()) {
      parsed.positional_.push_back(arg);
    } else {
      parsed.values_[current].push_back(arg);
    }
  }
  return parsed;
}

std::optional<std::string> ParsedArgs::value(const std::string& flag) const {
  auto it = values_.find(flag);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> ParsedArgs::values(const std::string& flag) const {
  auto it = values_.find(flag);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

Result<long long> ParsedArgs::integer(const std::string& flag, long long fallback) const {
  auto text = value(flag);
  if (!text) return fallback;
  try {
    size_t used = 0;
    long long number = std::stoll(*text, &used);
    if (used != text->size()) throw std::invalid_argument(*text);
    return number;
  } catch (const std::exception&) {
    return Status(ErrorCode::kInvalidArgument, "--" + flag + " needs an integer, not " + *text);
  }
}

int UsageError(const std::string& command, const std::string& message, const std::string& usage) {
  std::fprintf(stderr, "affmap %s: %s\nusage: %s\n", command.c_str(), message.c_str(), usage.c_str());
  return 2;
}

int Failure(const std::string& command, const Status& status) {
  std::fprintf(stderr, "affmap %s: %s\n", command.c_str(), status.ToString().c_str());
  return 1;
}

}  // namespace affmap::cli
