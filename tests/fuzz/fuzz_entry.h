// The entry point of a fuzz target, built two ways: as libFuzzer's LLVMFuzzerTestOneInput (clang,
// AFFMAP_FUZZ), or registered by name for fuzz_replay_test, which feeds it the committed seeds
// under tests/fuzz/seeds/<name>/ with any compiler (AFFMAP_FUZZ_REPLAY).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace affmap::fuzz {

/// One fuzz target: takes any bytes, returns 0; crashes (or aborts in FUZZ_CHECK) on a bug.
using FuzzFunction = int (*)(const uint8_t* data, size_t size);

/// Registers a target for the replay test; returns true so it can initialise a static.
bool RegisterFuzzTarget(const char* name, FuzzFunction function);

/// Aborts with the failed condition: a broken promise of the code under test.
[[noreturn]] inline void CheckFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "FUZZ_CHECK failed: %s at %s:%d\n", condition, file, line);
  std::abort();
}

}  // namespace affmap::fuzz

/// Aborts when `condition` is false (in fuzz and replay builds alike).
#define FUZZ_CHECK(condition) \
  ((condition) ? (void)0 : ::affmap::fuzz::CheckFailed(#condition, __FILE__, __LINE__))

#ifdef AFFMAP_FUZZ_REPLAY
/// Registers `function` under `name` for fuzz_replay_test.
#define AFFMAP_FUZZ_TARGET(name, function)              \
  static const bool affmap_fuzz_registered_##function = \
      ::affmap::fuzz::RegisterFuzzTarget(name, function)
#else
/// Makes `function` the libFuzzer entry point of this binary.
#define AFFMAP_FUZZ_TARGET(name, function)                                  \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { \
    return function(data, size);                                            \
  }
#endif
