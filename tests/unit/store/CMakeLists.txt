find_package(SQLite3 REQUIRED)
affmap_add_test(store_test
  SOURCES
    migration_test.cpp
    scan_test.cpp
    segment_test.cpp
    object_test.cpp
    model_job_test.cpp
    concurrency_test.cpp
    disk_full_test.cpp
  LIBS affmap_store SQLite::SQLite3)
