# module api: the HTTP layer (the only module that includes httplib.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(affmap_api STATIC
  api_server.cpp
  http_errors.cpp
  json_views.cpp
  metrics.cpp
  query_params.cpp
  request_guards.cpp
  route_helpers.cpp
  routes_models.cpp
  routes_scans.cpp
  routes_segments.cpp
  routes_service.cpp
)
target_link_libraries(affmap_api PUBLIC affmap_service PkgConfig::HTTPLIB PRIVATE affmap_schema)
target_compile_definitions(affmap_api PRIVATE AFFMAP_VERSION="${PROJECT_VERSION}")
