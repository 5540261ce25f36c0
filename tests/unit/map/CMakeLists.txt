find_package(octomap REQUIRED)
affmap_add_test(map_test
  SOURCES
    insert_test.cpp
    equivalence_test.cpp
    binary_test.cpp
    concurrency_test.cpp
    internals_test.cpp
    snapshot_test.cpp
  LIBS affmap_map affmap_cloud_io)
# The tests compare against plain OctoMap and look at the module's private headers.
target_include_directories(map_test SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(map_test PRIVATE ${OCTOMAP_LIBRARIES})
