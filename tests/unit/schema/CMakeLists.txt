affmap_add_test(schema_test
  SOURCES
    config_schema_test.cpp
    openapi_test.cpp
    request_schemas_test.cpp
    response_schemas_test.cpp
    schema_files_test.cpp
    validator_keywords_test.cpp
  LIBS affmap_schema)

# The learning module's Table II JSON against the contract's table2 schema.
if(TARGET affmap_learning)
  affmap_add_test(schema_table2_test
    SOURCES table2_contract_test.cpp
    LIBS affmap_schema affmap_learning)
endif()
