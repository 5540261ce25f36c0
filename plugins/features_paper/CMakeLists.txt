affmap_add_plugin(features_paper SOURCES paper_features.cpp
                  LIBS affmap_plugin_geometry nlohmann_json::nlohmann_json
                  KIND features VERSION 1.0.0
                  DESCRIPTION "The paper's Table I geometric features per segment")
