// `affmap info FILE...`: what each cloud file holds, or why it is refused.
#include <cstdio>

#include "app/cli/arg_parser.h"
#include "cloud_io/cloud_decode.h"

namespace affmap::cli {

int RunInfo(const Args& args) {
  const std::string usage = "affmap info FILE...";
  auto parsed = ParsedArgs::Parse(args, {});
  if (!parsed.ok()) return UsageError("info", parsed.status().message(), usage);
  if (parsed->positional().empty()) return UsageError("info", "no file given", usage);
  int refused = 0;
  for (const std::string& file : parsed->positional()) {
    auto info = InspectCloudFile(file);
    if (info.ok()) {
      std::printf("%s\n%s\n", file.c_str(), FormatCloudInfo(*info).c_str());
    } else {
      std::printf("%s\nrefused: %s\n", file.c_str(), info.status().ToString().c_str());
      ++refused;
    }
  }
  return refused == 0 ? 0 : 1;
}

}  // namespace affmap::cli
