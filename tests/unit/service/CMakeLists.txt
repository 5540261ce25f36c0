affmap_add_test(service_test
  SOURCES push_directions_test.cpp read_model_test.cpp worker_pool_test.cpp service_test.cpp
    model_swap_gate_test.cpp
  LIBS affmap_service affmap_synth affmap_cloud_io)
# The test classifier plugin (tests/plugins) that fails at its fit.
target_compile_definitions(service_test PRIVATE AFFMAP_TEST_PLUGIN_DIR="${AFFMAP_TEST_PLUGIN_DIR}")
add_dependencies(service_test affmap_test_plugins)
