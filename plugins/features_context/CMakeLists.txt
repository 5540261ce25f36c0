# plugin features_context
