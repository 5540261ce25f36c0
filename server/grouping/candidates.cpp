#include "grouping/candidates.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace affmap {
namespace {

/// Higher score first, then lower entropy, then lower id.
bool RanksBefore(const Candidate& a, const Candidate& b) {
  if (a.score != b.score) return a.score > b.score;
  if (a.entropy != b.entropy) return a.entropy < b.entropy;
  return a.id < b.id;
}

}  // namespace

double CandidateScore(float probability, double entropy, EntropyForm form) {
  const double p = std::clamp(static_cast<double>(probability), 0.0, 1.0);
  const double uncertainty = std::clamp(entropy / MaxLabelEntropy(form), 0.0, 1.0);
  return p * (1.0 - uncertainty);
}

Result<std::vector<Candidate>> RankCandidates(std::span<const CandidateInput> items, int affordance,
                                              const CandidateOptions& options) {
  if (affordance < 0 || affordance >= kNumLabels) {
    return Result<std::vector<Candidate>>(ErrorCode::kInvalidArgument,
                                          "affordance index " + std::to_string(affordance) +
                                              " is not in [0, " + std::to_string(kNumLabels) + ")");
  }
  std::vector<Candidate> ranked;
  ranked.reserve(items.size());
  for (const CandidateInput& item : items) {
    const float probability = item.probabilities[affordance];
    if (!(probability >= options.min_probability)) continue;
    const double score = CandidateScore(probability, item.entropy, options.entropy_form);
    if (std::isnan(score)) continue;
    ranked.push_back({item.id, probability, item.entropy, score});
  }
  std::sort(ranked.begin(), ranked.end(), RanksBefore);
  if (options.limit > 0 && ranked.size() > options.limit) ranked.resize(options.limit);
  return ranked;
}

}  // namespace affmap
