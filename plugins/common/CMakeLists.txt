add_library(affmap_plugin_geometry STATIC segment_geometry.cpp)
target_include_directories(affmap_plugin_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(affmap_plugin_geometry PUBLIC affmap_sdk Eigen3::Eigen)

# Shared by the classifier plugins: input checks, option parsing, the C ABI template.
add_library(affmap_classifier_common STATIC classifier_checks.cpp)
target_include_directories(affmap_classifier_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(affmap_classifier_common PUBLIC affmap_sdk Eigen3::Eigen
                      nlohmann_json::nlohmann_json)
