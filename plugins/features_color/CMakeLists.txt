# plugin features_color
