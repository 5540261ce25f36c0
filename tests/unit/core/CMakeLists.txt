affmap_add_test(core_test SOURCES pose_test.cpp scene_test.cpp LIBS affmap_core)
