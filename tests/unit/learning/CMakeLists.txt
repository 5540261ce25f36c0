affmap_add_test(learning_test
  SOURCES
    classifier_test.cpp
    cross_validation_test.cpp
    ensemble_test.cpp
    gbt_plugin_test.cpp
    logreg_plugin_test.cpp
    metrics_test.cpp
    model_file_test.cpp
    monotone_constraints_test.cpp
    prior_shift_test.cpp
  LIBS affmap_learning affmap_pipeline classifier_logreg classifier_gbt)
