# module plugin_host: finds plugin libraries in folders, reads their manifests, dlopens them,
# checks the ABI and the descriptor, and keeps the good ones open for the server's lifetime.
add_library(affmap_plugin_host STATIC
  descriptor_check.cpp
  library_scan.cpp
  plugin_host.cpp
  plugin_manifest.cpp
  plugin_trial.cpp
)
target_include_directories(affmap_plugin_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(affmap_plugin_host
  PUBLIC affmap_sdk
  PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
