// The model of the learned grouping: boosted trees that give the probability that two nearby
// segments belong to one object, from PairFeatures. A versioned JSON file written by
// `affmap train-grouping`; models/grouping-model.json is compiled in.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "classifier_gbt/boosted_model.h"

namespace affmap::plugins {

/// The "format" value of a grouping model file.
inline constexpr const char* kGroupingModelFormat = "affmap-grouping-model";
/// The link threshold `affmap train-grouping` writes: clusters merge while the mean probability
/// of their pairs is at least this (chosen on generated scenes and synthetic-office, README).
inline constexpr float kDefaultLinkThreshold = 0.3f;

/// A loaded grouping model.
class GroupingModel {
 public:
  /// Reads a model file's JSON; false with a message when it is not one or was trained on
  /// other pair features (this model is then unchanged). Never throws.
  bool Load(const nlohmann::json& file, std::string* error);
  /// The model compiled in (models/grouping-model.json); nullptr, and why in *error, when the
  /// build has none or it does not load.
  static const GroupingModel* Embedded(std::string* error = nullptr);

  /// Probability of "one object" per row of rows x PairFeatureNames().size() features.
  Eigen::VectorXf Predict(const Eigen::MatrixXf& features) const;
  /// Clusters merge while their pairs' mean probability is at least this.
  float link_threshold() const { return link_threshold_; }
  /// Segments whose bounding boxes are further apart are never paired (metres).
  float max_gap_m() const { return max_gap_m_; }

 private:
  gbt::Model trees_;
  float link_threshold_ = kDefaultLinkThreshold;
  float max_gap_m_ = 0.f;
};

/// The JSON of a grouping model file around trained trees.
nlohmann::json GroupingModelToJson(const gbt::Model& trees, float link_threshold, float max_gap_m,
                                   const nlohmann::json& training);

}  // namespace affmap::plugins
