# Each plugin builds twice: a static library the command line and tests link, and a loadable
# module (plugins/<name>.so) that affmapd dlopens through the affmap_plugin_v1 entry point.
#
# affmap_add_plugin(name SOURCES ... LIBS ... [KIND features|classifier] [VERSION x.y.z]
#                   [DESCRIPTION text]) also writes the manifest <name>.plugin.json beside the
# module, which the plugin host reads before loading it. KIND defaults to "classifier" for a name
# starting with classifier_ and "features" otherwise; VERSION defaults to 1.0.0. VERSION must
# match the version in the plugin's descriptor.
function(affmap_add_plugin name)
  cmake_parse_arguments(PLUGIN "" "KIND;VERSION;DESCRIPTION" "SOURCES;LIBS" ${ARGN})
  add_library(${name} STATIC ${PLUGIN_SOURCES})
  target_link_libraries(${name} PUBLIC affmap_sdk PRIVATE ${PLUGIN_LIBS})
  add_library(${name}_module MODULE ${PLUGIN_SOURCES} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/entry_point.cpp)
  target_compile_definitions(${name}_module PRIVATE AFFMAP_PLUGIN_DESCRIPTOR=${name}_descriptor)
  target_link_libraries(${name}_module PRIVATE affmap_sdk ${PLUGIN_LIBS})
  set_target_properties(${name}_module PROPERTIES OUTPUT_NAME ${name} PREFIX ""
                        LIBRARY_OUTPUT_DIRECTORY ${AFFMAP_PLUGIN_OUTPUT_DIR}
                        CXX_VISIBILITY_PRESET hidden)
  affmap_write_plugin_manifest(${name} "${PLUGIN_KIND}" "${PLUGIN_VERSION}"
                               "${PLUGIN_DESCRIPTION}")
endfunction()

# Writes ${AFFMAP_PLUGIN_OUTPUT_DIR}/<name>.plugin.json at generate time.
function(affmap_write_plugin_manifest name kind version description)
  if(NOT kind)
    if(name MATCHES "^classifier_")
      set(kind classifier)
    else()
      set(kind features)
    endif()
  endif()
  if(NOT kind MATCHES "^(features|classifier)$")
    message(FATAL_ERROR "plugin ${name}: KIND must be features or classifier, not ${kind}")
  endif()
  if(NOT version)
    set(version 1.0.0)
  endif()
  if(NOT description)
    set(description "affmap ${kind} plugin ${name}")
  endif()
  string(REPLACE "\\" "\\\\" description "${description}")
  string(REPLACE "\"" "\\\"" description "${description}")
  set(json "{\n  \"name\": \"${name}\",\n  \"kind\": \"${kind}\",\n")
  string(APPEND json "  \"version\": \"${version}\",\n  \"abi\": \"1.0\",\n")
  string(APPEND json "  \"library\": \"$<TARGET_FILE_NAME:${name}_module>\",\n")
  string(APPEND json "  \"description\": \"${description}\"\n}\n")
  file(GENERATE OUTPUT ${AFFMAP_PLUGIN_OUTPUT_DIR}/${name}.plugin.json CONTENT "${json}")
endfunction()

add_subdirectory(common)
add_subdirectory(features_paper)
add_subdirectory(features_color)
add_subdirectory(features_context)
add_subdirectory(classifier_logreg)
add_subdirectory(classifier_gbt)
