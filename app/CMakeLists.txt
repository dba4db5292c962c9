add_subdirectory(render)
add_subdirectory(offscreen)
if(PATHLAB_BUILD_GUI)
  add_subdirectory(charts)  # Qt Charts plots, used by the CLI and the GUI
endif()
add_subdirectory(cli)
if(PATHLAB_BUILD_GUI)
  add_subdirectory(gui)
endif()
