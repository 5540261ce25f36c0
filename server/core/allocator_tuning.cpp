#include "core/allocator_tuning.h"

#include <malloc.h>

#include <cstdlib>
#include <cstring>

namespace affmap {

void TuneAllocatorForFrames() {
  const char* defaults = std::getenv("AFFMAP_MALLOC_DEFAULTS");
  if (std::getenv("GLIBC_TUNABLES") != nullptr || (defaults && std::strcmp(defaults, "1") == 0)) {
    return;
  }
  constexpr int kMmapThresholdBytes = 64 << 20;
  constexpr int kTrimThresholdBytes = 256 << 20;
  mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes);
  mallopt(M_TRIM_THRESHOLD, kTrimThresholdBytes);
}

}  // namespace affmap
