# `pathlab`: the headless command line (check, plan, render, compare, merge, planners).
# It links OSMesa (through pathlab::offscreen) and so must not link Qt, whose GUI module pulls in libOpenGL:
# plots are drawn by the separate `pathlab-plot` program (below), which `pathlab compare` runs.
set(CLI_SOURCES main.cpp Commands.cpp Compare.cpp Reports.cpp ReportPlots.cpp ReportPictures.cpp Pictures.cpp
    RenderCommand.cpp)
add_executable(pathlab ${CLI_SOURCES})
target_link_libraries(pathlab PRIVATE pathlab::core pathlab::view pathlab::offscreen CLI11::CLI11)
pathlab_set_warnings(pathlab)
pathlab_precompile_headers(pathlab ${PATHLAB_PCH_CORE_HEADERS})
install(TARGETS pathlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TARGET pathlab-plot)
  add_dependencies(pathlab pathlab-plot)  # `pathlab compare` runs it to draw the plots
endif()
