# Examples of affmapd clients. Added by the top-level CMakeLists.txt; also builds on its own:
#   cmake -S examples -B build-examples && cmake --build build-examples
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(affmap_examples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  add_compile_options(-Wall -Wextra -Wno-unused-parameter)
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(AFFMAP_EXAMPLES_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# affmap_robot_client: uploads a scene's views and prints the liftable candidates.
add_executable(affmap_robot_client robot_client/robot_client.cpp)
target_link_libraries(affmap_robot_client PRIVATE PkgConfig::AFFMAP_EXAMPLES_HTTPLIB
                      nlohmann_json::nlohmann_json)
