#include "learning/ensemble.h"

#include <numeric>
#include <string>
#include <utility>

namespace affmap {
namespace {

/// The entries of values at rows, in their order.
template <typename T>
std::vector<T> Select(const std::vector<T>& values, const std::vector<Eigen::Index>& rows) {
  std::vector<T> selected;
  selected.reserve(rows.size());
  for (Eigen::Index row : rows) selected.push_back(values[static_cast<size_t>(row)]);
  return selected;
}

/// The rows of candidate_rows member trains on, and whether any of them is its own train-only row.
std::vector<Eigen::Index> MemberRows(const std::vector<int>& group_of_row,
                                     const std::vector<Eigen::Index>& candidate_rows, int member,
                                     int num_members, bool* has_own_rows) {
  std::vector<Eigen::Index> rows;
  *has_own_rows = false;
  for (Eigen::Index row : candidate_rows) {
    const int group = group_of_row[static_cast<size_t>(row)];
    if (!MemberTrainsOn(group, member, num_members)) continue;
    rows.push_back(row);
    *has_own_rows = *has_own_rows || group < 0;
  }
  return rows;
}

/// Whether rows are 0, 1, ..., num_rows - 1: every row, in order.
bool IsEveryRowInOrder(const std::vector<Eigen::Index>& rows, Eigen::Index num_rows) {
  if (static_cast<Eigen::Index>(rows.size()) != num_rows) return false;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i] != static_cast<Eigen::Index>(i)) return false;
  }
  return true;
}

/// Trains classifier on the features of rows, without copying the matrix when that is every row.
Status TrainOnRows(Classifier& classifier, const Eigen::MatrixXf& features,
                   const std::vector<Eigen::Index>& rows, const std::vector<LabelTruth>& targets,
                   const nlohmann::json& options) {
  if (IsEveryRowInOrder(rows, features.rows())) return classifier.Train(features, targets, options);
  return classifier.Train(features(rows, Eigen::all), targets, options);
}

}  // namespace

bool MemberTrainsOn(int group, int member, int num_members) {
  if (group >= 0 || num_members <= 1) return true;
  return group == TrainOnlyGroupOfMember(member);
}

std::string NumberedName(const std::string& noun, int index, int count) {
  return noun + " " + std::to_string(index + 1) + " of " + std::to_string(count);
}

std::string MemberName(int member, int num_members) {
  return NumberedName("member", member, num_members);
}

Result<TrainedMembers> TrainMembers(const Eigen::MatrixXf& features,
                                    const std::vector<LabelTruth>& targets,
                                    const std::vector<int>& group_of_row,
                                    const std::vector<Eigen::Index>& candidate_rows,
                                    int num_members, const affmap_plugin_descriptor* descriptor,
                                    const nlohmann::json& options, PriorSource prior) {
  if (num_members < 1) {
    return Status(ErrorCode::kInvalidArgument,
                  std::to_string(num_members) + " members: at least one is needed");
  }
  TrainedMembers trained;
  for (int member = 0; member < num_members; ++member) {
    const std::string name = num_members > 1 ? MemberName(member, num_members) + ": " : "";
    bool has_own_rows = false;
    const std::vector<Eigen::Index> rows =
        MemberRows(group_of_row, candidate_rows, member, num_members, &has_own_rows);
    if (num_members > 1 && !has_own_rows) {
      return Status(ErrorCode::kInvalidValue, name + "no train-only rows of its own");
    }
    Result<Classifier> classifier = Classifier::Create(descriptor);
    if (!classifier.ok()) return classifier.status();
    const std::vector<LabelTruth> member_targets = Select(targets, rows);
    Status status = TrainOnRows(*classifier, features, rows, member_targets, options);
    if (!status.ok()) return Status(status.code(), name + status.message());
    const LogOddsOffsets offsets = PriorOffsets(prior, member_targets, Select(group_of_row, rows));
    for (int label = 0; label < kNumLabels; ++label) {
      trained.offsets[label] += offsets[label] / num_members;
    }
    trained.classifiers.push_back(std::move(classifier).value());
  }
  return trained;
}

Result<TrainedMembers> TrainMembersOnEveryRow(const Eigen::MatrixXf& features,
                                              const std::vector<LabelTruth>& targets,
                                              const std::vector<int>& group_of_row, int num_members,
                                              const affmap_plugin_descriptor* descriptor,
                                              const nlohmann::json& options, PriorSource prior) {
  std::vector<Eigen::Index> every_row(static_cast<size_t>(features.rows()));
  std::iota(every_row.begin(), every_row.end(), Eigen::Index{0});
  return TrainMembers(features, targets, group_of_row, every_row, num_members, descriptor, options,
                      prior);
}

ModelFile TrainedModelFile(const TrainedMembers& trained, TrainingProvenance provenance) {
  ModelFile model;
  const Classifier& first = trained.classifiers.front();
  model.classifier_name = first.name();
  model.classifier_version = first.version();
  model.parameters = first.parameters();
  if (trained.classifiers.size() >= 2) {
    for (const Classifier& member : trained.classifiers) {
      model.members.push_back(member.parameters());
    }
  }
  model.log_odds_offsets = trained.offsets;
  model.feature_names = std::move(provenance.feature_names);
  model.robot_profile = provenance.robot_profile;
  model.training.scenes = std::move(provenance.scenes);
  model.training.segments = provenance.segments;
  model.training.created_at = CurrentUtcTimestamp();
  model.pipeline = std::move(provenance.pipeline);
  return model;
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
        sums[row][label] += ClampedLogOdds((*predicted)[row][label]);
      }
    }
  }
  std::vector<LabelProbabilities> mean(sums.size());
  const double count = static_cast<double>(classifiers.size());
  for (size_t row = 0; row < sums.size(); ++row) {
    for (int label = 0; label < kNumLabels; ++label) {
      mean[row][label] = static_cast<float>(Sigmoid(sums[row][label] / count));
    }
  }
  return mean;
}

}  // namespace affmap
