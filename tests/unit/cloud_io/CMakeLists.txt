affmap_add_test(cloud_io_test
  SOURCES
    lzf_test.cpp
    pcd_roundtrip_test.cpp
    pcd_fields_test.cpp
    pcd_malformed_test.cpp
    ply_test.cpp
    decode_test.cpp
    robustness_test.cpp
    shared_data_test.cpp
  LIBS affmap_cloud_io)
