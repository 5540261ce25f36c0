# libFuzzer targets, one per parser (docs/reliability.md). Built only with clang and
# -DAFFMAP_FUZZ=ON; deploy/run-fuzz.sh configures, builds and runs them. None needs PCL
# (fuzz_octree needs OctoMap).
if(NOT AFFMAP_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "AFFMAP_FUZZ needs clang (libFuzzer): the fuzz targets are not built with "
                  "${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

set(affmap_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
# The parsers' own libraries get coverage feedback and the sanitizers too.
foreach(lib affmap_core affmap_cloud_io affmap_schema affmap_map)
  target_compile_options(${lib} PRIVATE ${affmap_fuzz_flags})
endforeach()

# affmap_add_fuzzer(name SOURCES ... LIBS ...): one libFuzzer binary in <build>/fuzz/.
function(affmap_add_fuzzer name)
  cmake_parse_arguments(FUZZ "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${FUZZ_SOURCES})
  target_compile_options(${name} PRIVATE ${affmap_fuzz_flags})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${FUZZ_LIBS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

affmap_add_fuzzer(fuzz_pcd SOURCES fuzz_pcd.cpp LIBS affmap_cloud_io)
affmap_add_fuzzer(fuzz_ply SOURCES fuzz_ply.cpp LIBS affmap_cloud_io)
affmap_add_fuzzer(fuzz_lzf SOURCES fuzz_lzf.cpp LIBS affmap_cloud_io)
affmap_add_fuzzer(fuzz_scan_meta SOURCES fuzz_scan_meta.cpp LIBS affmap_core affmap_schema)
affmap_add_fuzzer(fuzz_octree SOURCES fuzz_octree.cpp LIBS affmap_map)

# The four api files the query target needs are compiled in directly: affmap_api links the service,
# and so PCL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
set(affmap_api_dir ${CMAKE_SOURCE_DIR}/server/api)
affmap_add_fuzzer(fuzz_query_params
  SOURCES fuzz_query_params.cpp ${affmap_api_dir}/query_params.cpp
          ${affmap_api_dir}/request_guards.cpp ${affmap_api_dir}/route_helpers.cpp
          ${affmap_api_dir}/http_errors.cpp
  LIBS affmap_core affmap_schema PkgConfig::HTTPLIB)

# Seeds derived from ../shared/data (a plain program, instrumented like the libraries).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_compile_options(fuzz_make_seeds PRIVATE ${affmap_fuzz_flags})
target_link_options(fuzz_make_seeds PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_link_libraries(fuzz_make_seeds PRIVATE affmap_cloud_io affmap_map)
set_target_properties(fuzz_make_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)

add_custom_target(affmap_fuzzers DEPENDS fuzz_pcd fuzz_ply fuzz_lzf fuzz_scan_meta fuzz_octree
                                         fuzz_query_params fuzz_make_seeds)
