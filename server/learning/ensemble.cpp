#include "learning/ensemble.h"

#include <algorithm>
#include <cmath>

namespace affmap {
namespace {

constexpr double kProbabilityClamp = 1e-7;

double LogOdds(double p) {
  const double clamped = std::clamp(p, kProbabilityClamp, 1.0 - kProbabilityClamp);
  return std::log(clamped / (1.0 - clamped));
}

/// The entries of values at rows, in their order.
template <typename T>
std::vector<T> Select(const std::vector<T>& values, const std::vector<Eigen::Index>& rows) {
  std::vector<T> selected;
  selected.reserve(rows.size());
  for (Eigen::Index row : rows) selected.push_back(values[static_cast<size_t>(row)]);
  return selected;
}

}  // namespace

bool MemberTrainsOn(int group, int member, int num_members) {
  if (group >= 0 || num_members <= 1) return true;
  return group == TrainOnlyGroupOfMember(member);
}

Result<TrainedMembers> TrainMembers(const Eigen::MatrixXf& features,
                                    const std::vector<LabelTruth>& targets,
                                    const std::vector<int>& group_of_row,
                                    const std::vector<Eigen::Index>& candidate_rows,
                                    int num_members, const affmap_plugin_descriptor* descriptor,
                                    const nlohmann::json& options, PriorSource prior) {
  TrainedMembers trained;
  for (int member = 0; member < num_members; ++member) {
    std::vector<Eigen::Index> rows;
    for (Eigen::Index row : candidate_rows) {
      if (MemberTrainsOn(group_of_row[static_cast<size_t>(row)], member, num_members)) {
        rows.push_back(row);
      }
    }
    const std::string name = "member " + std::to_string(member);
    if (rows.empty()) return Status(ErrorCode::kInvalidValue, name + " has no training rows");
    Result<Classifier> classifier = Classifier::Create(descriptor);
    if (!classifier.ok()) return classifier.status();
    const std::vector<LabelTruth> member_targets = Select(targets, rows);
    Status status = classifier->Train(features(rows, Eigen::all), member_targets, options);
    if (!status.ok()) {
      if (num_members == 1) return status;
      return Status(status.code(), name + ": " + status.message());
    }
    const LogOddsOffsets offsets = PriorOffsets(prior, member_targets, Select(group_of_row, rows));
    for (int label = 0; label < kNumLabels; ++label) {
      trained.offsets[label] += offsets[label] / num_members;
    }
    trained.classifiers.push_back(std::move(classifier).value());
  }
  return trained;
}

Result<std::vector<LabelProbabilities>> PredictMeanLogOdds(
    const std::vector<Classifier>& classifiers, const Eigen::MatrixXf& features) {
  if (classifiers.empty()) return Status(ErrorCode::kInvalidArgument, "no classifiers");
  if (classifiers.size() == 1) return classifiers.front().Predict(features);
  std::vector<std::array<double, kNumLabels>> sums(static_cast<size_t>(features.rows()));
  for (const Classifier& classifier : classifiers) {
    auto predicted = classifier.Predict(features);
    if (!predicted.ok()) return predicted.status();
    for (size_t row = 0; row < sums.size(); ++row) {
      for (int label = 0; label < kNumLabels; ++label) {
        sums[row][label] += LogOdds((*predicted)[row][label]);
      }
    }
  }
  std::vector<LabelProbabilities> mean(sums.size());
  const double count = static_cast<double>(classifiers.size());
  for (size_t row = 0; row < sums.size(); ++row) {
    for (int label = 0; label < kNumLabels; ++label) {
      mean[row][label] = static_cast<float>(1.0 / (1.0 + std::exp(-sums[row][label] / count)));
    }
  }
  return mean;
}

int MembersOfGroups(const std::vector<int>& group_of_row) {
  int members = 1;
  for (int group : group_of_row) {
    if (group < 0) members = std::max(members, -group);
  }
  return members;
}

}  // namespace affmap
