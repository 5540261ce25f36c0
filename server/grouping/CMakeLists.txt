# Grouping of segments into objects: label entropy, manipulation candidates, the paper's
# Algorithm 1 (iterative 2-means tree, section IV) and the multi-view merge (section V).
add_library(affmap_grouping STATIC
  candidates.cpp
  entropy.cpp
  kmeans_tree.cpp
  kmeans_tree_json.cpp
  kmeans_tree_queries.cpp
  merge_all_pairs.cpp
  merge_json.cpp
  merge_segments.cpp
  multiview_merge.cpp
  point_grid.cpp
  two_means.cpp
  union_find.cpp
)
target_link_libraries(affmap_grouping PUBLIC affmap_core Eigen3::Eigen)
