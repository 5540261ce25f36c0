#include "store/clock.h"

#include <chrono>
#include <cstdio>
#include <ctime>

namespace affmap::store {

std::string NowRfc3339() {
  const auto now = std::chrono::system_clock::now();
  const auto since_epoch_ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count();
  const std::time_t seconds = static_cast<std::time_t>(since_epoch_ms / 1000);
  const int milliseconds = static_cast<int>(since_epoch_ms % 1000);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[64];
  std::snprintf(text, sizeof(text), "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, milliseconds);
  return text;
}

}  // namespace affmap::store
