add_subdirectory(cli)
if(PATHLAB_BUILD_GUI)
  add_subdirectory(gui)
endif()
