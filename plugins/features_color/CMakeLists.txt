affmap_add_plugin(features_color SOURCES color_features.cpp LIBS affmap_plugin_geometry
                  KIND features VERSION 1.0.0
                  DESCRIPTION "Colour statistics per segment (RGB, HSV)")
