# module map: one map's occupancy octree. The only module that includes OctoMap.
find_package(octomap REQUIRED)

add_library(affmap_map STATIC
  batch_octree.cpp
  bt_format.cpp
  morton_voxel_set.cpp
  occupancy_map.cpp
  scan_rays.cpp
)
target_link_libraries(affmap_map PUBLIC affmap_core Eigen3::Eigen)
target_include_directories(affmap_map SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(affmap_map PRIVATE ${OCTOMAP_LIBRARIES})
