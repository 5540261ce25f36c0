// `affmap synth --out DIR --seeds A-B [--views N] [--profile FILE.json]`: generates labelled
// synthetic office scenes, one folder per seed.
#include <charconv>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/cli/commands.h"
#include "core/scene.h"
#include "synth/generator.h"

namespace affmap::cli {
namespace {

constexpr int kUsageError = 2;
constexpr int kFailure = 1;

constexpr const char* kUsage =
    "usage: affmap synth --out DIR --seeds A-B [--views N] [--profile FILE.json]\n"
    "  --out DIR           folder for the scene folders (scene_NNNN), created if missing\n"
    "  --seeds A-B         inclusive seed range, or a single seed A\n"
    "  --views N           head pans per scene, 1-8 (default 2)\n"
    "  --profile FILE      robot profile JSON (the spec's keys; default PR2)\n";

int UsageError(const std::string& message) {
  std::cerr << "affmap synth: " << message << "\n" << kUsage;
  return kUsageError;
}

std::optional<uint64_t> ParseUnsigned(const std::string& text) {
  uint64_t value = 0;
  const char* end = text.data() + text.size();
  auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) return std::nullopt;
  return value;
}

/// "A-B" or "A" into first and last seed.
bool ParseSeedRange(const std::string& text, uint64_t* first, uint64_t* last) {
  const size_t dash = text.find('-');
  const auto a = ParseUnsigned(text.substr(0, dash));
  const auto b = dash == std::string::npos ? a : ParseUnsigned(text.substr(dash + 1));
  if (!a || !b || *a > *b) return false;
  *first = *a;
  *last = *b;
  return true;
}

/// A profile file: the profile object itself, or any JSON with a "robot_profile" key.
Result<RobotProfile> ReadProfileFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status(ErrorCode::kNotFound, "cannot open " + path);
  try {
    const nlohmann::json json = nlohmann::json::parse(in);
    return RobotProfileFromJson(json.contains("robot_profile") ? json.at("robot_profile") : json);
  } catch (const std::exception& error) {
    return Status(ErrorCode::kInvalidArgument, path + ": " + error.what());
  }
}

}  // namespace

int RunSynth(const Args& args) {
  synth::SynthOptions options;
  bool have_seeds = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (i + 1 >= args.size()) return UsageError("missing value after " + flag);
    const std::string& value = args[++i];
    if (flag == "--out") {
      options.out_dir = value;
    } else if (flag == "--seeds") {
      if (!ParseSeedRange(value, &options.first_seed, &options.last_seed)) {
        return UsageError("--seeds wants A-B with A <= B, got \"" + value + "\"");
      }
      have_seeds = true;
    } else if (flag == "--views") {
      const auto views = ParseUnsigned(value);
      if (!views || *views < 1 || *views > static_cast<uint64_t>(synth::kMaxViews)) {
        return UsageError("--views wants 1-" + std::to_string(synth::kMaxViews) + ", got \"" +
                          value + "\"");
      }
      options.views = static_cast<int>(*views);
    } else if (flag == "--profile") {
      auto profile = ReadProfileFile(value);
      if (!profile.ok()) return UsageError("--profile: " + profile.status().ToString());
      options.profile = *profile;
    } else {
      return UsageError("unknown option " + flag);
    }
  }
  if (options.out_dir.empty()) return UsageError("--out is required");
  if (!have_seeds) return UsageError("--seeds is required");
  const Status status = synth::GenerateScenes(options, std::cerr);
  if (!status.ok()) {
    std::cerr << "affmap synth: " << status.ToString() << "\n";
    return kFailure;
  }
  return 0;
}

}  // namespace affmap::cli
