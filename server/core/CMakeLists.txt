add_library(affmap_core STATIC
  allocator_tuning.cpp
  cloud.cpp
  pose.cpp
  scene.cpp
  status.cpp
)
target_include_directories(affmap_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(affmap_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
