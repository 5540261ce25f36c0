# cmd_synth.cpp is compiled in here too, so its argument handling is tested with the module.
affmap_add_test(synth_test
  SOURCES
    cmd_synth_test.cpp
    generator_test.cpp
    geometry_test.cpp
    labelling_test.cpp
    layout_test.cpp
    sensor_test.cpp
    shared_data_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/../../../server/app/cli/cmd_synth.cpp
  LIBS affmap_synth)
