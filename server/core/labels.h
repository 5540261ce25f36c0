// The six affordance labels of the paper, in their fixed order.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace affmap {

/// Number of affordance labels.
inline constexpr int kNumLabels = 6;

/// Label names in the order used by every vector, model and file of affmap.
inline constexpr std::array<std::string_view, kNumLabels> kLabelNames = {
    "pushable_forward", "pushable_backward", "pushable_left",
    "pushable_right",   "liftable",          "graspable"};

/// Index of each label in kLabelNames.
enum LabelIndex : int {
  kPushableForward = 0,
  kPushableBackward = 1,
  kPushableLeft = 2,
  kPushableRight = 3,
  kLiftable = 4,
  kGraspable = 5,
};

/// Six probabilities, one per label.
using LabelProbabilities = std::array<float, kNumLabels>;
/// Six ground-truth booleans, one per label.
using LabelTruth = std::array<bool, kNumLabels>;

/// Index of a label name, or nothing when the name is not one of the six.
inline std::optional<int> LabelIndexOf(std::string_view name) {
  for (int i = 0; i < kNumLabels; ++i) {
    if (kLabelNames[i] == name) return i;
  }
  return std::nullopt;
}

}  // namespace affmap
