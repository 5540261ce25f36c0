# bench_merge: the multi-view merge of n synthetic segments (n = 100 ... 100,000), incremental
# (MultiViewMerger) against all pairs (MergeAllPairs). Output: <build>/bin/bench_merge.
add_executable(bench_merge bench_merge.cpp merge_inputs.cpp)
target_link_libraries(bench_merge PRIVATE affmap_grouping benchmark::benchmark)
