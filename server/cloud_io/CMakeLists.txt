# module cloud_io: PCD and PLY decoding from memory with limits, LZF, and the PCD writer.
# No PCL here on purpose: its readers crash on malformed input.
add_library(affmap_cloud_io STATIC
  cloud_decode.cpp
  decode_common.cpp
  lzf.cpp
  pcd_header.cpp
  pcd_point_data.cpp
  pcd_reader.cpp
  pcd_roles.cpp
  pcd_writer.cpp
  ply_header.cpp
  ply_reader.cpp
)
target_link_libraries(affmap_cloud_io PUBLIC affmap_core)
