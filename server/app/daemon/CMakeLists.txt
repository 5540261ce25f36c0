# affmapd: the server executable.
add_executable(affmapd main.cpp daemon_config.cpp)
target_link_libraries(affmapd PRIVATE affmap_api affmap_schema Threads::Threads)
target_include_directories(affmapd PRIVATE ${CMAKE_SOURCE_DIR}/server)
