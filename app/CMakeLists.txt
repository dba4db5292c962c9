add_subdirectory(render)
add_subdirectory(offscreen)
add_subdirectory(charts)  # the planner palette always; Qt Charts plots (pathlab-plot, GUI) with Qt
add_subdirectory(view)
add_subdirectory(cli)
if(PATHLAB_BUILD_GUI)
  add_subdirectory(gui)
endif()
