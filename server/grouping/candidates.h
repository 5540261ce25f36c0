// Ranking of manipulation candidates for one affordance (the paper's use of the lowest entropy:
// "we can find the segment of most certain affordance by searching for the lowest entropy").
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/labels.h"
#include "core/status.h"
#include "grouping/entropy.h"

namespace affmap {

/// One thing that could be manipulated: a segment, a tree node or a merged object.
struct CandidateInput {
  int64_t id = 0;                      ///< caller's key, reported back unchanged
  LabelProbabilities probabilities{};  ///< the six label probabilities
  double entropy = 0.0;                ///< LabelEntropy(probabilities) in the chosen form
};

/// Filters and limits of RankCandidates.
struct CandidateOptions {
  EntropyForm entropy_form = EntropyForm::kBernoulli;  ///< form the input entropies were made in
  float min_probability = 0.0f;  ///< drop items whose affordance probability is below this
  std::size_t limit = 0;         ///< keep at most this many (0: keep all)
};

/// One ranked candidate.
struct Candidate {
  int64_t id = 0;
  float probability = 0.0f;  ///< probability of the requested affordance
  double entropy = 0.0;      ///< the input entropy
  double score = 0.0;        ///< CandidateScore(probability, entropy, form)
};

/// score = p * (1 - H / H_max): the affordance probability p (clamped to [0, 1]) discounted by
/// the normalised uncertainty of the whole label vector. H_max is MaxLabelEntropy(form)
/// (6 ln 2 for Bernoulli, 6/e for the paper form) and H / H_max is clamped to [0, 1], so the
/// score lies in [0, 1]: 1 for a certain "yes", 0 for "no" or for a maximally uncertain vector.
double CandidateScore(float probability, double entropy, EntropyForm form);

/// The items ranked for affordance (a LabelIndex) by score, highest first; ties go to the lower
/// entropy, then to the lower id. Items below options.min_probability and items whose score is
/// NaN are dropped. kInvalidArgument when affordance is not in [0, kNumLabels).
Result<std::vector<Candidate>> RankCandidates(std::span<const CandidateInput> items, int affordance,
                                              const CandidateOptions& options);

}  // namespace affmap
