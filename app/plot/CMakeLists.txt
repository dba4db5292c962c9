# pathlab-plot: box plots of a comparison from its results.csv (Qt Charts, offscreen platform). A program of
# its own because Qt's GUI module links libOpenGL, which must not share a process with the CLI's OSMesa.
# It names its PNGs after the scenes in results.csv through core's Names.cpp (only that and Error.cpp, compiled in:
# linking all of pathlab::core would bring OMPL, FCL and the rest into a Qt program for two small functions).
add_executable(pathlab-plot main.cpp ${PROJECT_SOURCE_DIR}/core/src/Names.cpp ${PROJECT_SOURCE_DIR}/core/src/Error.cpp)
target_include_directories(pathlab-plot PRIVATE ${PROJECT_SOURCE_DIR}/core/include)
target_link_libraries(pathlab-plot PRIVATE pathlab::charts)
pathlab_set_warnings(pathlab-plot)
install(TARGETS pathlab-plot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
