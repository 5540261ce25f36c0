// Uncertainty of a label vector: the paper's entropy (section IV) and the Bernoulli form.
#pragma once

#include <span>
#include <string_view>

#include "core/labels.h"
#include "core/status.h"

namespace affmap {

/// How the entropy of a vector of independent label probabilities is computed.
///
/// kPaper: H = -sum_l p_l ln p_l, the formula of section IV. It is 0 for p_l = 0 and for p_l = 1,
///   but it is not symmetric about 0.5: each term peaks at p_l = 1/e (value 1/e), so p = 0.1
///   (0.230) counts as less certain than p = 0.9 (0.095), and p = 0.5 (0.347) is not the most
///   uncertain value. Its maximum over six labels is 6/e.
/// kBernoulli (default): H = -sum_l [p_l ln p_l + (1 - p_l) ln(1 - p_l)], the entropy of six
///   independent yes/no labels. Each term is 0 at p_l = 0 and 1, symmetric about 0.5 and peaks
///   there at ln 2, so "surely not" and "surely yes" are equally certain. Maximum 6 ln 2.
enum class EntropyForm { kPaper, kBernoulli };

/// Entropy in nats of the given label probabilities. Each value is clamped to [0, 1] and
/// 0 ln 0 is taken as 0; a NaN value makes the result NaN. Any number of labels is accepted.
double LabelEntropy(std::span<const float> probabilities,
                    EntropyForm form = EntropyForm::kBernoulli);

/// The largest entropy a vector of num_labels labels can have: num_labels * ln 2 for
/// kBernoulli, num_labels / e for kPaper.
double MaxLabelEntropy(EntropyForm form, int num_labels = kNumLabels);

/// "paper" or "bernoulli".
std::string_view EntropyFormName(EntropyForm form);

/// Reads "paper" or "bernoulli"; anything else is kInvalidArgument.
Result<EntropyForm> ParseEntropyForm(std::string_view name);

}  // namespace affmap
