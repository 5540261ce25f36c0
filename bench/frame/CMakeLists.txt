# bench_frame: one 640 x 480 frame end to end, affmap against the PCL region-growing tutorial
# pipeline. PCL is included by pcl_baseline.cpp only. Output: <build>/bin/bench_frame.
get_filename_component(AFFMAP_BENCH_DATA_DIR ${CMAKE_SOURCE_DIR}/../shared/data ABSOLUTE)

add_executable(bench_frame
  bench_frame.cpp
  frame_inputs.cpp
  pcl_baseline.cpp
)
target_compile_definitions(bench_frame PRIVATE AFFMAP_BENCH_DATA_DIR="${AFFMAP_BENCH_DATA_DIR}")
target_link_libraries(bench_frame PRIVATE affmap_pipeline benchmark::benchmark)

# The baseline, as server/segmentation/CMakeLists.txt adds PCL.
target_include_directories(bench_frame SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bench_frame PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(bench_frame PRIVATE pcl_common pcl_search pcl_features pcl_segmentation)
