# module service: the server's core below HTTP (uploads, read models, maps, models, jobs).
add_library(affmap_service STATIC
  affmap_service.cpp
  map_loading.cpp
  map_state.cpp
  pipeline_runtime.cpp
  push_directions.cpp
  read_model.cpp
  service_ingest.cpp
  service_models.cpp
  service_queries.cpp
  worker_pool.cpp
)
target_link_libraries(affmap_service
  PUBLIC affmap_pipeline affmap_store affmap_map affmap_plugin_host affmap_grouping
         nlohmann_json::nlohmann_json
  PRIVATE affmap_synth affmap_cloud_io Threads::Threads)
