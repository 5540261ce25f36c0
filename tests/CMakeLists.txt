find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that read ../shared/data find it here; they skip with a message when it is absent.
get_filename_component(AFFMAP_SHARED_DATA_DIR ${CMAKE_SOURCE_DIR}/../shared/data ABSOLUTE)

# The test plugins (tests/plugins): built into this folder before any test that loads them.
set(AFFMAP_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test-plugins)
add_subdirectory(plugins)

# The dashboard's browser tests: headless Chromium driven by playwright-core (tests/web).
if(TARGET affmap_web)
  add_test(NAME web_dashboard COMMAND ${AFFMAP_NODE} ${CMAKE_SOURCE_DIR}/tests/web/run.mjs)
  set_tests_properties(web_dashboard PROPERTIES
    ENVIRONMENT "AFFMAPD_BIN=$<TARGET_FILE:affmapd>;CHROMIUM=/usr/bin/chromium;WEB_DIR=${CMAKE_BINARY_DIR}/web;AFFMAP_SHARED_DATA_DIR=${AFFMAP_SHARED_DATA_DIR};SCREENSHOT_DIR=${CMAKE_BINARY_DIR}/screenshots"
    SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE LABELS browser)
endif()

# affmap_add_test(name SOURCES ... LIBS ... [NOT_SANITIZED]): one gtest binary, registered with
# CTest. Every binary without NOT_SANITIZED is listed in <build>/sanitized-tests.txt, the list
# deploy/run-sanitizers.sh runs under ASan + UBSan.
function(affmap_add_test name)
  cmake_parse_arguments(TEST "NOT_SANITIZED" "" "SOURCES;LIBS" ${ARGN})
  if(NOT TEST_NOT_SANITIZED)
    set_property(GLOBAL APPEND PROPERTY AFFMAP_SANITIZED_TESTS ${name})
  endif()
  add_executable(${name} ${TEST_SOURCES})
  target_link_libraries(${name} PRIVATE ${TEST_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    AFFMAP_SHARED_DATA_DIR="${AFFMAP_SHARED_DATA_DIR}"
    AFFMAP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# Every folder under unit/ with a CMakeLists.txt is one module's tests.
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${test_dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
foreach(suite integration reliability fuzz/replay)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
get_property(sanitized_tests GLOBAL PROPERTY AFFMAP_SANITIZED_TESTS)
list(JOIN sanitized_tests "\n" sanitized_lines)
file(WRITE ${CMAKE_BINARY_DIR}/sanitized-tests.txt "${sanitized_lines}\n")

# Command-line checks of `affmap` that run the binary itself.
add_test(NAME cli_train_also_train
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/train_also_train.sh $<TARGET_FILE:affmap>)
set_tests_properties(cli_train_also_train PROPERTIES TIMEOUT 300 LABELS cli)
add_test(NAME cli_train_members
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/train_members.sh $<TARGET_FILE:affmap>)
set_tests_properties(cli_train_members PROPERTIES TIMEOUT 300 LABELS cli)
add_test(NAME cli_train_grouping
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/train_grouping.sh $<TARGET_FILE:affmap>)
set_tests_properties(cli_train_grouping PROPERTIES TIMEOUT 300 LABELS cli)
add_test(NAME cli_train_monotone
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/train_monotone.sh $<TARGET_FILE:affmap>)
set_tests_properties(cli_train_monotone PROPERTIES TIMEOUT 300 LABELS cli)
add_test(NAME cli_train_prior
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/train_prior.sh $<TARGET_FILE:affmap>)
set_tests_properties(cli_train_prior PROPERTIES TIMEOUT 300 LABELS cli)
add_test(NAME cli_blockers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/blockers.sh $<TARGET_FILE:affmap>)
set_tests_properties(cli_blockers PROPERTIES TIMEOUT 300 LABELS cli)
add_test(NAME cli_pipeline_record
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/pipeline_record.sh $<TARGET_FILE:affmap>)
set_tests_properties(cli_pipeline_record PROPERTIES TIMEOUT 300 LABELS cli)
