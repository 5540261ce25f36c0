# module learning: classifier plugin wrapper, model files, Table II metrics, grouped cross-validation.
add_library(affmap_learning STATIC
  classifier.cpp
  cross_validation.cpp
  ensemble.cpp
  fold_assignment.cpp
  metrics.cpp
  metrics_report.cpp
  model_file.cpp
  monotone_constraints.cpp
  prior_shift.cpp
)
target_include_directories(affmap_learning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(affmap_learning
  PUBLIC affmap_core affmap_sdk Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE classifier_logreg classifier_gbt)
