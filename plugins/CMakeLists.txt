# Each plugin builds twice: a static library the command line and tests link, and a loadable
# module (plugins/<name>.so) that affmapd dlopens through the affmap_plugin_v1 entry point.
function(affmap_add_plugin name)
  cmake_parse_arguments(PLUGIN "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} STATIC ${PLUGIN_SOURCES})
  target_link_libraries(${name} PUBLIC affmap_sdk PRIVATE ${PLUGIN_LIBS})
  add_library(${name}_module MODULE ${PLUGIN_SOURCES} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/entry_point.cpp)
  target_compile_definitions(${name}_module PRIVATE AFFMAP_PLUGIN_DESCRIPTOR=${name}_descriptor)
  target_link_libraries(${name}_module PRIVATE affmap_sdk ${PLUGIN_LIBS})
  set_target_properties(${name}_module PROPERTIES OUTPUT_NAME ${name} PREFIX ""
                        LIBRARY_OUTPUT_DIRECTORY ${AFFMAP_PLUGIN_OUTPUT_DIR}
                        CXX_VISIBILITY_PRESET hidden)
endfunction()

add_subdirectory(common)
add_subdirectory(features_paper)
add_subdirectory(features_color)
add_subdirectory(features_context)
add_subdirectory(classifier_logreg)
