affmap_add_plugin(features_context SOURCES context_features.cpp object_hypotheses.cpp
                  LIBS affmap_plugin_geometry nlohmann_json::nlohmann_json
                  KIND features VERSION 1.0.0
                  DESCRIPTION "Object-context features measured on object hypotheses")
