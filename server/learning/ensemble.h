// Models trained side by side whose log-odds are averaged: one member per set of train-only rows
// (generated scenes, say), each trained on every scored row and its own set. A model then
// depends less on which generated scenes happened to train it.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/labels.h"
#include "core/status.h"
#include "learning/classifier.h"
#include "learning/model_file.h"
#include "learning/prior_shift.h"
#include "sdk/affmap_plugin.h"

namespace affmap {

/// The group id of the train-only rows of member `member` (0, 1, ...): -1 - member. Every
/// negative group is train-only; member 0's, -1, is the group every train-only row of a single
/// model gets (kTrainOnlyGroup).
constexpr int TrainOnlyGroupOfMember(int member) { return -1 - member; }

/// How messages name item `index` (0, 1, ...) of `count` things called `noun`, counting from one:
/// NumberedName("fold", 0, 4) is "fold 1 of 4".
std::string NumberedName(const std::string& noun, int index, int count);
/// NumberedName("member", member, num_members).
std::string MemberName(int member, int num_members);

/// Whether member `member` of num_members trains on a row of this group: every scored row
/// (group >= 0); with one member every train-only row, else only those of its own group.
bool MemberTrainsOn(int group, int member, int num_members);

/// Trained members and the offsets their mean log-odds are shifted by.
struct TrainedMembers {
  std::vector<Classifier> classifiers;  ///< one per member, in member order
  LogOddsOffsets offsets{};             ///< the mean of each member's PriorOffsets over its rows
};

/// Trains num_members (>= 1) fresh classifiers of descriptor with options, each on the rows of
/// candidate_rows (indices into features, targets and group_of_row) that MemberTrainsOn allows.
/// With two or more members, one without train-only rows of its own is an error naming it, and
/// so is a member's failed training; fewer than one member is an error.
Result<TrainedMembers> TrainMembers(const Eigen::MatrixXf& features,
                                    const std::vector<LabelTruth>& targets,
                                    const std::vector<int>& group_of_row,
                                    const std::vector<Eigen::Index>& candidate_rows,
                                    int num_members, const affmap_plugin_descriptor* descriptor,
                                    const nlohmann::json& options, PriorSource prior);

/// TrainMembers over every row of features, in order.
Result<TrainedMembers> TrainMembersOnEveryRow(const Eigen::MatrixXf& features,
                                              const std::vector<LabelTruth>& targets,
                                              const std::vector<int>& group_of_row, int num_members,
                                              const affmap_plugin_descriptor* descriptor,
                                              const nlohmann::json& options, PriorSource prior);

/// What a trained model file records besides its classifiers: the rows' layout and origin.
struct TrainingProvenance {
  std::vector<std::string> feature_names;  ///< the feature columns, in order
  RobotProfile robot_profile;              ///< the profile the training labels were computed with
  std::vector<std::string> scenes;         ///< where the training rows came from
  size_t segments = 0;                     ///< training rows
  nlohmann::json pipeline = nlohmann::json::object();  ///< the pipeline record (pipeline_record.h)
};

/// The model file of trained members (at least one, as TrainMembers makes them): the first's
/// plugin name, version and parameters, every member's parameters when there are two or more (a
/// format_version 2 file), their offsets, the provenance, and now as its creation time. Metrics
/// are left empty.
ModelFile TrainedModelFile(const TrainedMembers& trained, TrainingProvenance provenance);

/// Probabilities from the mean of the classifiers' log-odds (ClampedLogOdds of each); one
/// classifier's output unchanged. No offsets are applied.
Result<std::vector<LabelProbabilities>> PredictMeanLogOdds(
    const std::vector<Classifier>& classifiers, const Eigen::MatrixXf& features);

}  // namespace affmap
