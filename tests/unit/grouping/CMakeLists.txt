affmap_add_test(grouping_test
  SOURCES
    candidates_test.cpp
    entropy_test.cpp
    kmeans_tree_test.cpp
    merge_scenes.cpp
    multiview_merge_test.cpp
    two_means_test.cpp
  LIBS affmap_grouping)
