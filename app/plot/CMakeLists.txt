# pathlab-plot: box plots of a comparison from its results.csv (Qt Charts, offscreen platform). A program of
# its own because Qt's GUI module links libOpenGL, which must not share a process with the CLI's OSMesa.
add_executable(pathlab-plot main.cpp)
target_link_libraries(pathlab-plot PRIVATE pathlab::charts)
pathlab_set_warnings(pathlab-plot)
install(TARGETS pathlab-plot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
