add_executable(affmap main.cpp)
target_link_libraries(affmap PRIVATE affmap_core)
target_compile_definitions(affmap PRIVATE AFFMAP_VERSION="${PROJECT_VERSION}")
