add_subdirectory(cli)
if(TARGET affmap_api)
  add_subdirectory(daemon)
endif()
