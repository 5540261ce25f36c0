# fuzz_replay_test: every committed seed of tests/fuzz/seeds/ through its fuzz target, with the
# normal compiler and flags (so also under AFFMAP_SANITIZE). Crashes found by fuzzing stay fixed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(api_dir ${CMAKE_SOURCE_DIR}/server/api)
set(replay_sources fuzz_replay_test.cpp ${fuzz_dir}/fuzz_pcd.cpp ${fuzz_dir}/fuzz_ply.cpp
                   ${fuzz_dir}/fuzz_lzf.cpp ${fuzz_dir}/fuzz_scan_meta.cpp ${fuzz_dir}/fuzz_octree.cpp)

# fuzz_query_params needs clang's header-only FuzzedDataProvider; gcc gets a copy of it alone
# (clang's include folder also holds clang's own builtin headers).
file(GLOB fdp_candidates /usr/lib/llvm-*/lib/clang/*/include/fuzzer/FuzzedDataProvider.h)
if(fdp_candidates)
  list(GET fdp_candidates 0 fdp_header)
  configure_file(${fdp_header} ${CMAKE_CURRENT_BINARY_DIR}/fdp/fuzzer/FuzzedDataProvider.h COPYONLY)
  list(APPEND replay_sources ${fuzz_dir}/fuzz_query_params.cpp ${api_dir}/query_params.cpp
       ${api_dir}/request_guards.cpp ${api_dir}/route_helpers.cpp ${api_dir}/http_errors.cpp)
else()
  message(STATUS "fuzz_replay_test: no FuzzedDataProvider.h (install clang): fuzz_query_params "
                 "seeds are not replayed")
endif()

affmap_add_test(fuzz_replay_test
  SOURCES ${replay_sources}
  LIBS affmap_cloud_io affmap_schema affmap_map PkgConfig::HTTPLIB)
target_compile_definitions(fuzz_replay_test PRIVATE AFFMAP_FUZZ_REPLAY)
target_include_directories(fuzz_replay_test PRIVATE ${fuzz_dir} ${CMAKE_CURRENT_BINARY_DIR}/fdp)
