#include "grouping/entropy.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace affmap {
namespace {

/// -p ln p with 0 ln 0 = 0.
double NegativePLogP(double p) { return p > 0.0 ? -p * std::log(p) : 0.0; }

/// One label's contribution to the entropy.
double LabelTerm(float probability, EntropyForm form) {
  const double p = std::clamp(static_cast<double>(probability), 0.0, 1.0);
  if (std::isnan(p)) return p;
  if (form == EntropyForm::kPaper) return NegativePLogP(p);
  return NegativePLogP(p) + NegativePLogP(1.0 - p);
}

}  // namespace

double LabelEntropy(std::span<const float> probabilities, EntropyForm form) {
  double entropy = 0.0;
  for (const float probability : probabilities) entropy += LabelTerm(probability, form);
  return entropy;
}

double MaxLabelEntropy(EntropyForm form, int num_labels) {
  const double per_label = form == EntropyForm::kPaper ? 1.0 / std::numbers::e : std::numbers::ln2;
  return num_labels * per_label;
}

std::string_view EntropyFormName(EntropyForm form) {
  return form == EntropyForm::kPaper ? "paper" : "bernoulli";
}

Result<EntropyForm> ParseEntropyForm(std::string_view name) {
  if (name == "paper") return EntropyForm::kPaper;
  if (name == "bernoulli") return EntropyForm::kBernoulli;
  return Result<EntropyForm>(
      ErrorCode::kInvalidArgument,
      "unknown entropy form '" + std::string(name) + "' (expected 'paper' or 'bernoulli')");
}

}  // namespace affmap
