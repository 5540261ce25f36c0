affmap_add_test(pipeline_test
  SOURCES segmentation_test.cpp features_test.cpp scene_prediction_test.cpp accuracy_floor_test.cpp
          thread_count_test.cpp pipeline_config_test.cpp voxel_index_test.cpp
          segmentation_quality_test.cpp learned_grouping_test.cpp object_evidence_test.cpp
          pipeline_record_test.cpp segment_outline_test.cpp scene_features_test.cpp
          view_visibility_test.cpp
          surface_layers_test.cpp
  LIBS affmap_pipeline affmap_synth affmap_grouping features_paper features_context
       affmap_plugin_geometry)
