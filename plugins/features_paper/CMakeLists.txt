# plugin features_paper
