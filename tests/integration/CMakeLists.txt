# Integration tests: start the real affmapd on a free loopback port and drive it over HTTP with
# cpp-httplib. The server binary is this build's affmapd when the target exists, else
# AFFMAPD_BIN_PATH; the environment variable AFFMAPD_BIN overrides both at run time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(SQLite3 REQUIRED)

set(AFFMAPD_BIN_PATH "${CMAKE_BINARY_DIR}/bin/affmapd" CACHE FILEPATH
    "affmapd for the integration tests when this build has no affmapd target")
if(TARGET affmapd)
  set(itest_server_bin "$<TARGET_FILE:affmapd>")
else()
  set(itest_server_bin "${AFFMAPD_BIN_PATH}")
endif()

add_library(affmap_itest_support STATIC
  http_util.cpp
  server_process.cpp
  suite_server.cpp
  test_clouds.cpp
)
target_link_libraries(affmap_itest_support PUBLIC
  PkgConfig::HTTPLIB nlohmann_json::nlohmann_json affmap_schema GTest::gtest Threads::Threads)
target_compile_definitions(affmap_itest_support PRIVATE
  AFFMAPD_BIN_DEFAULT="${itest_server_bin}"
  AFFMAP_BUILTIN_PLUGIN_DIR="${AFFMAP_PLUGIN_OUTPUT_DIR}"
  AFFMAP_TEST_PLUGIN_DIR="${AFFMAP_TEST_PLUGIN_DIR}")
target_compile_definitions(affmap_itest_support PUBLIC AFFMAP_VERSION="${PROJECT_VERSION}")

affmap_add_test(affmapd_api_test
  SOURCES
    api_endpoints_test.cpp
    auth_test.cpp
    hostile_test.cpp
    limits_test.cpp
    plugins_test.cpp
  LIBS affmap_itest_support)
affmap_add_test(affmapd_data_test
  SOURCES data_files_test.cpp
  LIBS affmap_itest_support)
affmap_add_test(affmapd_lifecycle_test
  SOURCES
    durability_test.cpp
    models_test.cpp
  LIBS affmap_itest_support SQLite::SQLite3)

# Building the tests builds the server and its plugins first; a build folder that only builds
# the tests (and runs them with AFFMAPD_BIN against another build) turns this off.
option(AFFMAP_ITEST_BUILD_SERVER "Integration tests depend on the affmapd and plugin targets" ON)
foreach(test_target affmapd_api_test affmapd_data_test affmapd_lifecycle_test)
  add_dependencies(${test_target} affmap_test_plugins)
  if(AFFMAP_ITEST_BUILD_SERVER)
    foreach(server_target affmapd features_paper_module features_color_module
                          features_context_module classifier_logreg_module)
      if(TARGET ${server_target})
        add_dependencies(${test_target} ${server_target})
      endif()
    endforeach()
  endif()
endforeach()
