# pathlab_core: robot model and kinematics, FCL collision checking, scene files, OMPL problem set-up.
# No Qt, no GL.
# src/*.cpp and the folders of private parts (src/scene/: the scene reader, writer, MoveIt import, geometry).
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pathlab_core STATIC ${CORE_SOURCES})
add_library(pathlab::core ALIAS pathlab_core)
set_target_properties(pathlab_core PROPERTIES EXPORT_NAME core)
target_include_directories(pathlab_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pathlab_core
  PUBLIC pathlab::planners ompl::ompl Eigen3::Eigen fcl
  PRIVATE urdfdom::urdfdom_model yaml-cpp Threads::Threads ${CMAKE_DL_LIBS})
pathlab_set_warnings(pathlab_core)

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS pathlab_core EXPORT pathlabTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
