# The default model (models/default-model.json) is compiled in, so that a fresh clone needs no
# model file and the server has an embedded default.
set(AFFMAP_DEFAULT_MODEL ${CMAKE_SOURCE_DIR}/models/default-model.json)
affmap_read_model_json(${AFFMAP_DEFAULT_MODEL} AFFMAP_DEFAULT_MODEL_JSON)
configure_file(embedded_model.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_model.cpp @ONLY)

add_library(affmap_pipeline STATIC
  affordance_model.cpp
  feature_extractor.cpp
  labelled_rows.cpp
  model_evaluation.cpp
  segmentation_quality.cpp
  grouping_rows.cpp
  pipeline_config_json.cpp
  pipeline_record.cpp
  scene_prediction.cpp
  scene_views.cpp
  view_pipeline.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_model.cpp
)
target_link_libraries(affmap_pipeline
  PUBLIC affmap_core affmap_sdk affmap_segmentation affmap_cloud_io affmap_learning affmap_grouping
  PRIVATE features_paper features_color features_context affmap_plugin_geometry)
