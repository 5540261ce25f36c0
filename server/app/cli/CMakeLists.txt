add_executable(affmap
  main.cpp
  arg_parser.cpp
  pipeline_setup.cpp
  cmd_info.cpp
  cmd_train.cpp
  cmd_train_grouping.cpp
  cmd_eval.cpp
  cmd_predict.cpp
  cmd_demo.cpp
  cmd_synth.cpp
  cmd_blockers.cpp
)
target_include_directories(affmap PRIVATE ${CMAKE_SOURCE_DIR}/server)
target_link_libraries(affmap PRIVATE affmap_pipeline affmap_grouping affmap_synth affmap_learning
                                     features_context classifier_gbt affmap_plugin_geometry)
target_compile_definitions(affmap PRIVATE AFFMAP_VERSION="${PROJECT_VERSION}")
