# bench_map: OccupancyMap::InsertScan against plain OcTree::insertPointCloud (discretize off and
# on) at 0.05 m with a 5 m range, on office1.pcd and a synthetic 640 x 480 view.
# Output: <build>/bin/bench_map.
get_filename_component(AFFMAP_BENCH_DATA_DIR ${CMAKE_SOURCE_DIR}/../shared/data ABSOLUTE)
find_package(octomap REQUIRED)

add_executable(bench_map bench_map.cpp)
target_compile_definitions(bench_map PRIVATE AFFMAP_BENCH_DATA_DIR="${AFFMAP_BENCH_DATA_DIR}")
target_link_libraries(bench_map PRIVATE affmap_map affmap_cloud_io benchmark::benchmark)
# The baseline is plain OctoMap.
target_include_directories(bench_map SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(bench_map PRIVATE ${OCTOMAP_LIBRARIES})
