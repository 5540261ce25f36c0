affmap_add_test(service_test
  SOURCES push_directions_test.cpp read_model_test.cpp worker_pool_test.cpp service_test.cpp
    model_swap_gate_test.cpp
  LIBS affmap_service affmap_synth affmap_cloud_io)
# The test classifier plugin (tests/plugins) that fails at its fit.
if(NOT TARGET affmap_test_plugins)
  add_subdirectory(${CMAKE_SOURCE_DIR}/tests/plugins ${CMAKE_BINARY_DIR}/tests/plugins)
endif()
target_compile_definitions(service_test PRIVATE
  AFFMAP_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins")
add_dependencies(service_test affmap_test_plugins)
