# pathlab_core: robot model and kinematics, FCL collision checking, scene files, OMPL problem set-up.
# No Qt, no GL.
# src/*.cpp and the folders of private parts (src/scene/: the scene reader, writer, MoveIt import, geometry;
# src/robot/: URDF text checks and link geometry; src/mesh/: mesh files through assimp, convex hulls through Qhull).
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pathlab_core STATIC ${CORE_SOURCES})
add_library(pathlab::core ALIAS pathlab_core)
set_target_properties(pathlab_core PROPERTIES EXPORT_NAME core)
target_include_directories(pathlab_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pathlab_core
  PUBLIC pathlab::planners ompl::ompl Eigen3::Eigen
  PRIVATE fcl urdfdom::urdfdom_model yaml-cpp assimp::assimp Qhull::qhull_r tinyxml2::tinyxml2 Threads::Threads
          ${CMAKE_DL_LIBS}
  # Header-only Boost.Math (Statistics.cpp), needed only to build core: not part of the installed interface.
  $<BUILD_INTERFACE:Boost::headers>)
pathlab_set_warnings(pathlab_core)
pathlab_precompile_headers(pathlab_core ${PATHLAB_PCH_CORE_HEADERS})

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS pathlab_core EXPORT pathlabCoreTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The paper's Table 4 (scenes/paper/table4.csv) is data that the comparison report reads at run time: beside an
# installed executable, else in this source tree, else under the configured install prefix.
set_source_files_properties(src/PaperTable4.cpp PROPERTIES COMPILE_DEFINITIONS
  "PATHLAB_SOURCE_SCENES_DIR=\"${PROJECT_SOURCE_DIR}/scenes\";PATHLAB_INSTALL_SCENES_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/pathlab/scenes\"")

# What the logs' header lines say (RunEnvironment.h): PathLab's version, and the installed OMPL's version as its CMake
# package gave it at configure time (cmake/Dependencies.cmake), for when ompl/config.h's OMPL_VERSION is blank.
set_source_files_properties(src/RunEnvironment.cpp PROPERTIES COMPILE_DEFINITIONS
  "PATHLAB_VERSION=\"${PROJECT_VERSION}\";PATHLAB_OMPL_PACKAGE_VERSION=\"${PATHLAB_OMPL_PACKAGE_VERSION}\"")
