# Reliability suite (issue 5): crash consistency under kill -9, bad input, concurrency, disk full,
# and the soak client that deploy/run-soak.sh runs. Like the integration tests, these start the
# real affmapd: this build's when the target exists, else AFFMAPD_BIN_PATH; the environment
# variable AFFMAPD_BIN overrides both at run time. They reuse the integration helpers
# (affmap_itest_support: server_process.h, suite_server.h, http_util.h, test_clouds.h).
if(NOT TARGET affmap_itest_support)
  message(STATUS "reliability tests skipped: tests/integration (affmap_itest_support) is not configured")
  return()
endif()
find_package(SQLite3 REQUIRED)

add_library(affmap_rtest_support STATIC reliability_util.cpp)
target_include_directories(affmap_rtest_support PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/integration)
target_link_libraries(affmap_rtest_support PUBLIC affmap_itest_support SQLite::SQLite3)

# NOT_SANITIZED: their timings and process kills are what they test, not memory errors.
affmap_add_test(affmapd_crash_test SOURCES crash_consistency_test.cpp LIBS affmap_rtest_support
                NOT_SANITIZED)
affmap_add_test(affmapd_bad_input_test SOURCES bad_input_test.cpp LIBS affmap_rtest_support
                NOT_SANITIZED)
affmap_add_test(affmapd_concurrency_test SOURCES concurrency_test.cpp LIBS affmap_rtest_support
                NOT_SANITIZED)
affmap_add_test(affmapd_disk_full_test SOURCES disk_full_test.cpp LIBS affmap_rtest_support
                NOT_SANITIZED)

# The soak client: deploy/run-soak.sh runs it for 10 minutes with the 10 % RSS bound after a
# 2-minute warm-up. CI runs a 45-second smoke of the same mixed load (uploads, deletes, label
# edits, queries): no 5xx, no lost answer, consistent scans; its RSS bound is loose (100 %)
# because RSS only levels off after about a minute (docs/reliability-suite.md).
add_executable(affmap_soak soak_client.cpp)
target_link_libraries(affmap_soak PRIVATE affmap_rtest_support)
set_target_properties(affmap_soak PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME affmap_soak_short
  COMMAND affmap_soak --seconds 45 --warmup-seconds 15 --sample-seconds 5
          --max-growth-percent 300)  # a smoke run: the 10 % bound needs the full warm-up (run-soak.sh)
set_tests_properties(affmap_soak_short PROPERTIES TIMEOUT 180)

# As in tests/integration: building these builds the server and its plugins first, unless
# AFFMAP_ITEST_BUILD_SERVER is OFF (tests run with AFFMAPD_BIN against another build).
if(NOT DEFINED AFFMAP_ITEST_BUILD_SERVER OR AFFMAP_ITEST_BUILD_SERVER)
  foreach(test_target affmapd_crash_test affmapd_bad_input_test affmapd_concurrency_test
                      affmapd_disk_full_test affmap_soak)
    foreach(server_target affmapd features_paper_module features_color_module
                          features_context_module classifier_logreg_module)
      if(TARGET ${server_target})
        add_dependencies(${test_target} ${server_target})
      endif()
    endforeach()
  endforeach()
endif()
