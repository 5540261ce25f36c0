affmap_add_plugin(features_paper SOURCES paper_features.cpp
                  LIBS affmap_plugin_geometry nlohmann_json::nlohmann_json)
