# bench_scale: cost per frame against points per frame, affmap against the PCL tutorial
# pipeline of bench/frame (its pcl_baseline.cpp is compiled in), on one synthetic office view
# rendered at QVGA, VGA, 1280 x 480 and 1280 x 960. Output: <build>/bin/bench_scale.
# server_scale.sh (query latency and memory against scans in a map) needs no build.
set(frame_dir ${CMAKE_CURRENT_SOURCE_DIR}/../frame)
add_executable(bench_scale bench_scale.cpp scale_inputs.cpp ${frame_dir}/pcl_baseline.cpp)
target_include_directories(bench_scale PRIVATE ${frame_dir})
target_link_libraries(bench_scale PRIVATE affmap_pipeline affmap_synth benchmark::benchmark)

# The baseline, as bench/frame adds PCL.
target_include_directories(bench_scale SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bench_scale PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(bench_scale PRIVATE pcl_common pcl_search pcl_features pcl_segmentation)
