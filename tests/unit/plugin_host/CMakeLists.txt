affmap_add_test(plugin_host_test
  SOURCES
    builtin_plugins_test.cpp
    broken_plugins_test.cpp
    folder_test.cpp
    lifetime_test.cpp
    manifest_test.cpp
  LIBS affmap_plugin_host nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(plugin_host_test PRIVATE
  AFFMAP_TEST_PLUGIN_DIR="${AFFMAP_TEST_PLUGIN_DIR}"
  AFFMAP_BUILTIN_PLUGIN_DIR="${AFFMAP_PLUGIN_OUTPUT_DIR}")
# The libraries the tests dlopen must exist before they run.
add_dependencies(plugin_host_test affmap_test_plugins features_paper_module features_color_module
                 features_context_module classifier_logreg_module)
