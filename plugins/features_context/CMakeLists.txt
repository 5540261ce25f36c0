# The grouping model (models/grouping-model.json, written by `affmap train-grouping`) is compiled
# in. A build without it refuses the default `"grouping": "learned"` (naming the missing model);
# `"grouping": "rules"` still works.
set(AFFMAP_GROUPING_MODEL ${CMAKE_SOURCE_DIR}/models/grouping-model.json)
affmap_read_model_json(${AFFMAP_GROUPING_MODEL} AFFMAP_GROUPING_MODEL_JSON)
configure_file(embedded_grouping_model.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/embedded_grouping_model.cpp @ONLY)

affmap_add_plugin(features_context
                  SOURCES context_features.cpp object_hypotheses.cpp occupancy_grid.cpp segment_relations.cpp
                          segment_pairs.cpp segment_outline.cpp grouping_model.cpp view_visibility.cpp
                          ${CMAKE_CURRENT_BINARY_DIR}/embedded_grouping_model.cpp
                  LIBS affmap_plugin_geometry nlohmann_json::nlohmann_json classifier_gbt
                  KIND features VERSION 1.0.0
                  DESCRIPTION "Object-context features measured on object hypotheses")
# Direct linkers (the grouping trainer) include "features_context/grouping_model.h".
target_include_directories(features_context PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
