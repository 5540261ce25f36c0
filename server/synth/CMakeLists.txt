# module synth: the office scene generator (layout, labelling rules, Kinect v1 ray caster).
add_library(affmap_synth STATIC
  colours.cpp
  furniture.cpp
  generator.cpp
  geometry.cpp
  labelling.cpp
  layout.cpp
  placement.cpp
  random.cpp
  raycast.cpp
  room.cpp
  sample_box.cpp
  sample_furniture.cpp
  sample_small.cpp
  sensor.cpp
  sensor_rig.cpp
)
target_link_libraries(affmap_synth PUBLIC affmap_core affmap_cloud_io)
