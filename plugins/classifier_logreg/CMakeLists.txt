# plugin classifier_logreg: one L2-regularised logistic regression per label (Newton / IRLS).
affmap_add_plugin(classifier_logreg
  SOURCES
    classifier_logreg.cpp
    binary_logistic.cpp
    logreg_model.cpp
    logreg_options.cpp
    standardizer.cpp
  LIBS affmap_classifier_common Eigen3::Eigen nlohmann_json::nlohmann_json
  KIND classifier VERSION 1.0.0
  DESCRIPTION "Per-label L2-regularised logistic regression")
# Direct linkers include "classifier_logreg/classifier_logreg.h" for the descriptor function.
target_include_directories(classifier_logreg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
