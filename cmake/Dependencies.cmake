# Every third-party dependency is found here, once, from Debian bookworm's packages.
include_guard(GLOBAL)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# OMPL 1.5.2 exports variables, not a target: wrap them once in an imported interface target.
find_package(ompl 1.5 REQUIRED)
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  target_include_directories(ompl::ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(ompl::ompl INTERFACE ${OMPL_LIBRARIES} Eigen3::Eigen)
endif()

# The version of the installed OMPL, for the logs: Debian's ompl/config.h leaves OMPL_VERSION blank, while its CMake
# package (omplConfig.cmake) sets it. Core bakes it in (core/CMakeLists.txt, RunEnvironment.cpp).
set(PATHLAB_OMPL_PACKAGE_VERSION "${OMPL_VERSION}")
if(NOT PATHLAB_OMPL_PACKAGE_VERSION)
  set(PATHLAB_OMPL_PACKAGE_VERSION "${ompl_VERSION}")  # omplConfigVersion.cmake's PACKAGE_VERSION
endif()
# Boost.Math's distributions (header-only; OMPL depends on Boost already) for the comparison statistics.
find_package(Boost 1.74 REQUIRED)

find_package(fcl 0.7 REQUIRED)          # exports the bare target `fcl`
find_package(urdfdom REQUIRED)          # urdfdom::urdfdom_model
find_package(yaml-cpp REQUIRED)         # yaml-cpp
find_package(CLI11 REQUIRED)            # CLI11::CLI11
find_package(assimp 5 REQUIRED)         # assimp::assimp (meshes: STL, OBJ, DAE)
find_package(Qhull REQUIRED)            # Qhull::qhull_r (convex hulls, reentrant C API)
find_package(tinyxml2 REQUIRED)         # tinyxml2::tinyxml2 (SRDF, package.xml)
find_package(Threads REQUIRED)

if(PATHLAB_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts Test)
endif()
if(PATHLAB_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(PATHLAB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
