# module schema: JSON Schema (draft 2020-12 subset) validation against schemas/*.schema.json and
# the self-contained OpenAPI document. The build embeds every schemas/*.json into a generated
# source, rebuilt whenever one of them changes (a new file re-runs the configure step).
file(GLOB affmap_schema_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/schemas/*.json)
set(affmap_embedded_schemas ${CMAKE_CURRENT_BINARY_DIR}/embedded_schemas.cpp)
add_custom_command(
  OUTPUT ${affmap_embedded_schemas}
  COMMAND ${CMAKE_COMMAND} -DSCHEMA_DIR=${CMAKE_SOURCE_DIR}/schemas
          -DOUTPUT=${affmap_embedded_schemas} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_schemas.cmake
  DEPENDS ${affmap_schema_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_schemas.cmake
  COMMENT "Embedding schemas/*.json"
  VERBATIM)

add_library(affmap_schema STATIC
  json_schema.cpp
  openapi_bundle.cpp
  schema_refs.cpp
  validator.cpp
  validator_keywords.cpp
  ${affmap_embedded_schemas}
)
target_link_libraries(affmap_schema PUBLIC affmap_core nlohmann_json::nlohmann_json)
