# Test plugins: one good feature plugin, a set of broken ones and a classifier whose fit fails,
# each a MODULE built from test_plugin.c with defines, into ${AFFMAP_TEST_PLUGIN_DIR} with
# manifests (tests/CMakeLists.txt names the folder).
add_custom_target(affmap_test_plugins)

# affmap_add_test_plugin(file_stem [DIR subfolder] [DEFINES ...]): <dir>/<file_stem>.so.
function(affmap_add_test_plugin stem)
  cmake_parse_arguments(TP "" "DIR" "DEFINES" ${ARGN})
  set(target affmap_test_plugin_${stem})
  add_library(${target} MODULE test_plugin.c)
  target_link_libraries(${target} PRIVATE affmap_sdk)
  target_compile_definitions(${target} PRIVATE ${TP_DEFINES})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${stem} PREFIX ""
                        LIBRARY_OUTPUT_DIRECTORY ${AFFMAP_TEST_PLUGIN_DIR}/${TP_DIR}
                        C_VISIBILITY_PRESET hidden)
  add_dependencies(affmap_test_plugins ${target})
endfunction()

# affmap_add_test_manifest(file_stem text): <stem>.plugin.json with that text.
function(affmap_add_test_manifest stem text)
  file(GENERATE OUTPUT ${AFFMAP_TEST_PLUGIN_DIR}/${stem}.plugin.json CONTENT "${text}")
endfunction()

affmap_add_test_plugin(good_features)
affmap_add_test_manifest(good_features
  "{\"name\": \"good_features\", \"kind\": \"features\", \"version\": \"0.1.0\", \"abi\": \"1.0\", \"library\": \"good_features.so\", \"description\": \"test\"}\n")
# Sorts after good_features.so, so it is the duplicate.
affmap_add_test_plugin(good_features_copy DEFINES [[TP_NAME="good_features"]])
affmap_add_test_plugin(abi_major_2 DEFINES TP_ABI_MAJOR=2)
affmap_add_test_plugin(abi_minor_newer DEFINES TP_ABI_MINOR=AFFMAP_ABI_MINOR+1)
affmap_add_test_plugin(no_entry DEFINES [[TP_NAME="no_entry"]] TP_NO_ENTRY)
affmap_add_test_plugin(null_descriptor DEFINES TP_NULL_DESCRIPTOR)
affmap_add_test_plugin(create_fails DEFINES [[TP_NAME="create_fails"]] TP_CREATE_FAILS)
affmap_add_test_plugin(null_vtable DEFINES [[TP_NAME="null_vtable"]] TP_NULL_VTABLE)
affmap_add_test_plugin(null_compute DEFINES [[TP_NAME="null_compute"]] TP_NULL_COMPUTE)
affmap_add_test_plugin(unknown_kind DEFINES [[TP_NAME="unknown_kind"]] TP_KIND=7)
affmap_add_test_plugin(bad_manifest DEFINES [[TP_NAME="bad_manifest"]])
affmap_add_test_manifest(bad_manifest "{\"name\": \"bad_manifest\", \"kind\": ")
affmap_add_test_plugin(manifest_mismatch DEFINES [[TP_NAME="manifest_mismatch"]])
affmap_add_test_manifest(manifest_mismatch
  "{\"name\": \"someone_else\", \"kind\": \"features\", \"library\": \"manifest_mismatch.so\"}\n")
affmap_add_test_plugin(manifest_wrong_kind DEFINES [[TP_NAME="manifest_wrong_kind"]])
affmap_add_test_manifest(manifest_wrong_kind "{\"name\": \"manifest_wrong_kind\", \"kind\": \"classifier\"}\n")
# In a subfolder: the host scans non-recursively and must not see it.
affmap_add_test_plugin(nested DIR nested DEFINES [[TP_NAME="nested"]])
# A classifier whose fit fails beyond the service's two-row trial, alone in its folder so that a
# service can load it without the broken plugins beside it.
affmap_add_test_plugin(fit_fails DIR classifiers DEFINES [[TP_NAME="fit_fails"]] TP_CLASSIFIER)
affmap_add_test_manifest(classifiers/fit_fails
  "{\"name\": \"fit_fails\", \"kind\": \"classifier\", \"version\": \"0.1.0\", \"abi\": \"1.0\", \"library\": \"fit_fails.so\", \"description\": \"test\"}\n")
# Not a library at all, and a file that is not a *.so.
file(GENERATE OUTPUT ${AFFMAP_TEST_PLUGIN_DIR}/not_elf.so CONTENT "this is not a shared library\n")
file(GENERATE OUTPUT ${AFFMAP_TEST_PLUGIN_DIR}/readme.txt CONTENT "not a plugin\n")
