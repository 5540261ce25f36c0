#include "service/push_directions.h"

#include <array>
#include <cmath>
#include <numbers>

namespace affmap {
namespace {

/// Label of the push direction at 0, 90, 180, 270 degrees counter-clockwise from the base's +x.
constexpr std::array<int, 4> kLabelAtQuarterTurn = {kPushableForward, kPushableLeft,
                                                    kPushableBackward, kPushableRight};

/// The scanned probability of pushing towards angle_rad (scan base frame), interpolated.
float ProbabilityTowards(const LabelProbabilities& scanned, double angle_rad) {
  const double quarter = std::numbers::pi / 2;
  double turns = std::fmod(angle_rad / quarter, 4.0);
  if (turns < 0) turns += 4.0;
  const int lower = static_cast<int>(std::floor(turns)) % 4;
  const int upper = (lower + 1) % 4;
  const double weight_upper = turns - std::floor(turns);
  return static_cast<float>((1.0 - weight_upper) * scanned[kLabelAtQuarterTurn[lower]] +
                            weight_upper * scanned[kLabelAtQuarterTurn[upper]]);
}

}  // namespace

LabelProbabilities ReorientPushProbabilities(const LabelProbabilities& probabilities,
                                             double yaw_scan_rad, double yaw_query_rad) {
  LabelProbabilities out = probabilities;
  const double offset = yaw_query_rad - yaw_scan_rad;
  for (int quarter = 0; quarter < 4; ++quarter) {
    const double asked = offset + quarter * std::numbers::pi / 2;
    out[kLabelAtQuarterTurn[quarter]] = ProbabilityTowards(probabilities, asked);
  }
  return out;
}

}  // namespace affmap
