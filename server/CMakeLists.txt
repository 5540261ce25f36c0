# One target per module; dependencies point one way: app -> pipeline -> modules -> core/sdk.
add_library(affmap_sdk INTERFACE)
target_include_directories(affmap_sdk INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(cloud_io)
add_subdirectory(grouping)
add_subdirectory(segmentation)
add_subdirectory(synth)
add_subdirectory(learning)
add_subdirectory(pipeline)
# Server modules; each is added once its folder has a CMakeLists.txt.
foreach(module store map plugin_host schema service api)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(app)
