affmap_add_test(service_test
  SOURCES push_directions_test.cpp read_model_test.cpp worker_pool_test.cpp service_test.cpp
    model_swap_gate_test.cpp
  LIBS affmap_service affmap_synth affmap_cloud_io)
