// affmap: the command line of the affordance-mapping pipeline.
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "app/cli/commands.h"
#include "core/allocator_tuning.h"

namespace {

using Command = int (*)(const affmap::cli::Args&);

const std::map<std::string, Command>& Commands() {
  static const std::map<std::string, Command> commands = {
      {"synth", &affmap::cli::RunSynth},       {"info", &affmap::cli::RunInfo},
      {"train", &affmap::cli::RunTrain},       {"eval", &affmap::cli::RunEval},
      {"predict", &affmap::cli::RunPredict},   {"demo", &affmap::cli::RunDemo},
      {"blockers", &affmap::cli::RunBlockers}, {"train-grouping", &affmap::cli::RunTrainGrouping},
  };
  return commands;
}

int PrintUsage(FILE* out) {
  std::fprintf(out,
               "affmap %s: affordance maps from depth scans\n\n"
               "  affmap synth   --out DIR --seeds A-B [--views N]\n"
               "  affmap train   --scenes DIR... --out MODEL [--folds K]\n"
               "  affmap train-grouping --scenes DIR... --out FILE [--config FILE]\n"
               "  affmap eval    --scenes DIR... [--model MODEL]\n"
               "  affmap predict --scene DIR [--model MODEL] --out FILE\n"
               "  affmap info    FILE...\n"
               "  affmap blockers --scenes DIR...\n"
               "  affmap demo    [--out DIR]\n",
               AFFMAP_VERSION);
  return out == stdout ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  affmap::TuneAllocatorForFrames();
  if (argc < 2) return PrintUsage(stderr);
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") return PrintUsage(stdout);
  if (name == "--version") {
    std::printf("affmap %s\n", AFFMAP_VERSION);
    return 0;
  }
  auto it = Commands().find(name);
  if (it == Commands().end()) {
    std::fprintf(stderr, "affmap: unknown command '%s'\n", name.c_str());
    return PrintUsage(stderr);
  }
  return it->second(affmap::cli::Args(argv + 2, argv + argc));
}
