#include "learning/prior_shift.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <nlohmann/json.hpp>

namespace affmap {
namespace {

/// Log-odds of a label's smoothed frequency: (positives + 0.5) / (rows + 1).
double SmoothedLogOdds(size_t positives, size_t rows) {
  const double frequency = (static_cast<double>(positives) + 0.5) / (static_cast<double>(rows) + 1);
  return std::log(frequency / (1 - frequency));
}

}  // namespace

Result<PriorSource> PriorSourceFromName(std::string_view name) {
  if (name == "training") return PriorSource::kTrainingRows;
  if (name == "scored") return PriorSource::kScoredRows;
  return Status(ErrorCode::kInvalidArgument,
                "prior must be training or scored, not '" + std::string(name) + "'");
}

std::string PriorSourceName(PriorSource source) {
  return source == PriorSource::kScoredRows ? "scored" : "training";
}

Status CheckPriorSourceFits(PriorSource source, const nlohmann::json& options) {
  if (source != PriorSource::kScoredRows || !options.is_object()) return Status::Ok();
  const auto balance = options.find("balance_classes");
  if (balance == options.end() || *balance != true) return Status::Ok();
  return Status(ErrorCode::kInvalidValue,
                "prior \"scored\" shifts the training rows' label frequencies, which "
                "balance_classes replaces with one half: use one or the other");
}

LogOddsOffsets ScoredPriorOffsets(const std::vector<LabelTruth>& targets,
                                  const std::vector<int>& group_of_row) {
  assert(targets.size() == group_of_row.size());
  LogOddsOffsets offsets{};
  const size_t rows = targets.size();
  size_t scored_rows = 0;
  std::array<size_t, kNumLabels> positives{}, scored_positives{};
  for (size_t r = 0; r < rows; ++r) {
    const bool scored = group_of_row[r] >= 0;
    scored_rows += scored;
    for (int label = 0; label < kNumLabels; ++label) {
      positives[label] += targets[r][label];
      scored_positives[label] += scored && targets[r][label];
    }
  }
  if (scored_rows == 0 || scored_rows == rows) return offsets;
  for (int label = 0; label < kNumLabels; ++label) {
    offsets[label] = SmoothedLogOdds(scored_positives[label], scored_rows) -
                     SmoothedLogOdds(positives[label], rows);
  }
  return offsets;
}

LogOddsOffsets PriorOffsets(PriorSource source, const std::vector<LabelTruth>& targets,
                            const std::vector<int>& group_of_row) {
  if (source == PriorSource::kTrainingRows) return LogOddsOffsets{};
  return ScoredPriorOffsets(targets, group_of_row);
}

double ClampedLogOdds(double p) {
  const double clamped = std::clamp(p, 1e-7, 1 - 1e-7);
  return std::log(clamped / (1 - clamped));
}

double Sigmoid(double log_odds) { return 1 / (1 + std::exp(-log_odds)); }

void ApplyLogOddsOffsets(const LogOddsOffsets& offsets,
                         std::vector<LabelProbabilities>* probabilities) {
  for (int label = 0; label < kNumLabels; ++label) {
    if (offsets[label] == 0) continue;
    for (LabelProbabilities& row : *probabilities) {
      row[label] = static_cast<float>(Sigmoid(ClampedLogOdds(row[label]) + offsets[label]));
    }
  }
}

}  // namespace affmap
