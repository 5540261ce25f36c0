# plugin classifier_gbt: per label, gradient-boosted regression trees on the logistic loss.
affmap_add_plugin(classifier_gbt
  SOURCES
    classifier_gbt.cpp
    boosted_model.cpp
    feature_bins.cpp
    gbt_model_json.cpp
    gbt_options.cpp
    regression_tree.cpp
  LIBS affmap_classifier_common Eigen3::Eigen nlohmann_json::nlohmann_json
  KIND classifier VERSION 1.0.0
  DESCRIPTION "Per-label gradient-boosted trees (second-order boosting on quantile bins)")
# Direct linkers include "classifier_gbt/classifier_gbt.h" for the descriptor function.
target_include_directories(classifier_gbt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
