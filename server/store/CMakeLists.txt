# module store: the server's SQLite database (WAL, numbered migrations). The only module that
# includes sqlite3.h.
find_package(SQLite3 REQUIRED)
add_library(affmap_store STATIC
  blob_codec.cpp
  clock.cpp
  map_queries.cpp
  migrations.cpp
  model_queries.cpp
  object_queries.cpp
  reader_pool.cpp
  scan_queries.cpp
  segment_queries.cpp
  sqlite_connection.cpp
  store.cpp
  transaction.cpp
)
target_link_libraries(affmap_store
  PUBLIC affmap_core
  PRIVATE affmap_cloud_io SQLite::SQLite3 nlohmann_json::nlohmann_json)
