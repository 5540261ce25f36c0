cmake_minimum_required(VERSION 3.25)
project(affmap VERSION 0.2.0 LANGUAGES C CXX)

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
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PCL 1.12 REQUIRED COMPONENTS common kdtree search features segmentation)

# Paths the command line and tests fall back on when none is given.
set(AFFMAP_SOURCE_DIR ${CMAKE_SOURCE_DIR})

# affmap_read_model_json(path var): the text of a committed model file in var ("" when the file
# is absent), re-configuring when it changes; the file is then compiled in as a string.
function(affmap_read_model_json path var)
  set(text "")
  if(EXISTS ${path})
    file(READ ${path} text)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
  endif()
  set(${var} "${text}" PARENT_SCOPE)
endfunction()

add_subdirectory(server)
add_subdirectory(plugins)
# The dashboard (web/), bundled with esbuild into build/web, where affmapd looks by default.
option(AFFMAP_BUILD_WEB "Build the web dashboard into build/web (needs node and npm)" ON)
find_program(AFFMAP_NPM npm)
find_program(AFFMAP_NODE node)
if(AFFMAP_BUILD_WEB AND AFFMAP_NPM AND AFFMAP_NODE)
  set(AFFMAP_WEB_DIR ${CMAKE_BINARY_DIR}/web)
  file(GLOB AFFMAP_WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/web/src/*.js)
  add_custom_command(
    OUTPUT ${AFFMAP_WEB_DIR}/app.js
    COMMAND sh ${CMAKE_SOURCE_DIR}/web/build.sh ${AFFMAP_WEB_DIR}
    DEPENDS ${AFFMAP_WEB_SOURCES}
            ${CMAKE_SOURCE_DIR}/web/index.html ${CMAKE_SOURCE_DIR}/web/style.css
            ${CMAKE_SOURCE_DIR}/web/favicon.svg ${CMAKE_SOURCE_DIR}/web/build.sh
            ${CMAKE_SOURCE_DIR}/web/package.json ${CMAKE_SOURCE_DIR}/web/package-lock.json
    COMMENT "Bundling the web dashboard into ${AFFMAP_WEB_DIR}"
    VERBATIM)
  add_custom_target(affmap_web ALL DEPENDS ${AFFMAP_WEB_DIR}/app.js)
elseif(AFFMAP_BUILD_WEB)
  message(WARNING "node or npm not found: the web dashboard is not built")
endif()

# libFuzzer targets of every parser (clang only; deploy/run-fuzz.sh builds and runs them).
option(AFFMAP_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
if(AFFMAP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(EXISTS ${CMAKE_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
if(AFFMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AFFMAP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
