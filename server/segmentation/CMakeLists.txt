# PCL is included by pcl_segmenter.cpp only: it is the slowest file to compile.
add_library(affmap_segmentation STATIC
  organised_segmenter.cpp
  pcl_segmenter.cpp
  segmentation_config.cpp
)
target_link_libraries(affmap_segmentation PUBLIC affmap_core)
target_include_directories(affmap_segmentation SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(affmap_segmentation PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(affmap_segmentation PRIVATE pcl_common pcl_search pcl_features pcl_segmentation)
