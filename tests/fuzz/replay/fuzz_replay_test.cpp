// Runs every committed seed under tests/fuzz/seeds/<target>/ (hand-written inputs and the
// regression inputs of crashes found by fuzzing) through its fuzz target once. Built with any
// compiler, so that the normal and the sanitizer test runs replay them too.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "fuzz_entry.h"

namespace affmap::fuzz {
namespace {

std::map<std::string, FuzzFunction>& Targets() {
  static std::map<std::string, FuzzFunction> targets;
  return targets;
}

std::vector<uint8_t> ReadBytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(file), {});
}

class FuzzReplay : public testing::TestWithParam<std::string> {};

TEST_P(FuzzReplay, EverySeedRunsCleanly) {
  const std::filesystem::path dir =
      std::filesystem::path(AFFMAP_SOURCE_DIR) / "tests/fuzz/seeds" / GetParam();
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  const FuzzFunction target = Targets().at(GetParam());
  int seeds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    SCOPED_TRACE(entry.path().string());
    const std::vector<uint8_t> bytes = ReadBytes(entry.path());
    EXPECT_EQ(target(bytes.data(), bytes.size()), 0);
    ++seeds;
  }
  EXPECT_GT(seeds, 0) << "no seeds in " << dir;
}

std::vector<std::string> TargetNames() {
  std::vector<std::string> names;
  for (const auto& [name, function] : Targets()) names.push_back(name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Seeds, FuzzReplay, testing::ValuesIn(TargetNames()),
                         [](const auto& info) { return info.param; });

}  // namespace

bool RegisterFuzzTarget(const char* name, FuzzFunction function) {
  Targets()[name] = function;
  return true;
}

}  // namespace affmap::fuzz
