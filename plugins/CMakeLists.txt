# pathlab_planners: the paper's planners (AStar, Bezier, ...) as a shared OMPL plugin library.
# Links OMPL and Eigen only, so any OMPL program can link it or dlopen it.
# src/: the planner classes; src/search/: the best-first search shell and the graphs AStar and WorkspaceAStar drive
# it over; src/bezier/: the Bezier planners' private parts, one job per file (plugins/README.md). Private headers
# are included as "search/..." and "bezier/...".
file(GLOB PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/search/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/bezier/*.cpp)
add_library(pathlab_planners SHARED ${PLANNER_SOURCES})
add_library(pathlab::planners ALIAS pathlab_planners)
include(GenerateExportHeader)
generate_export_header(pathlab_planners
  BASE_NAME PATHLAB_PLANNERS
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/pathlab/planners/Export.h)
set_target_properties(pathlab_planners PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME planners)
target_include_directories(pathlab_planners PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(pathlab_planners PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pathlab_planners PUBLIC ompl::ompl Eigen3::Eigen)
pathlab_set_warnings(pathlab_planners)
pathlab_precompile_headers(pathlab_planners ${PATHLAB_PCH_PLANNERS_HEADERS})

install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS pathlab_planners EXPORT pathlabPlannersTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# pkg-config for programs that do not use CMake: `pkg-config --cflags --libs pathlab-planners` (OMPL and Eigen
# come through Requires). The prefix is found from the .pc file's own place, so the install can be moved.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/pathlab-planners.pc.in ${CMAKE_CURRENT_BINARY_DIR}/pathlab-planners.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pathlab-planners.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
