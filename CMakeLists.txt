# PathLab: an OMPL workbench for the Lab-Volt 5250 (see README.md).
# This file is the table of contents; dependencies are found once in cmake/Dependencies.cmake.
cmake_minimum_required(VERSION 3.22)
project(pathlab VERSION 0.1.0 DESCRIPTION "OMPL path-planning workbench" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PATHLAB_BUILD_GUI "Build the Qt 6 desktop app and Qt Charts plots" ON)
option(PATHLAB_BUILD_TESTS "Build the test suite" ON)
option(PATHLAB_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(PATHLAB_WERROR "Treat compiler warnings as errors (CI)" OFF)

include(GNUInstallDirs)
# The build tree has the install tree's layout (build/bin, build/lib), and every binary is linked with its
# install RUNPATH, relative to $ORIGIN, from the start: nothing is rewritten at install time, so CMake never pads
# a RUNPATH with empty entries, which glibc reads as the current folder (a library planted where a user runs
# build/bin/pathlab would load). tests/security/check_runpath.sh checks every built and installed binary.
file(RELATIVE_PATH PATHLAB_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/${PATHLAB_BIN_TO_LIB}")

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/PrecompiledHeaders.cmake)

add_subdirectory(plugins)
# The planners library needs no RUNPATH (OMPL and Eigen come from the system's folders).
set_target_properties(pathlab_planners PROPERTIES INSTALL_RPATH "")
add_subdirectory(core)
add_subdirectory(app)

if(PATHLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PATHLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)
