cmake_minimum_required(VERSION 3.25)
project(affmap VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AFFMAP_BUILD_TESTS "Build the unit and integration tests" ON)
option(AFFMAP_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(AFFMAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(AFFMAP_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(AFFMAP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PCL 1.12 REQUIRED COMPONENTS common kdtree search features segmentation)

# Paths the command line and tests fall back on when none is given.
set(AFFMAP_SOURCE_DIR ${CMAKE_SOURCE_DIR})

add_subdirectory(server)
add_subdirectory(plugins)
if(AFFMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AFFMAP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
