# Loads libpathlab_planners.so at run time with dlopen() and allocates its planners by name, as a host
# program that knows nothing of PathLab at build time would. It uses PathLab's headers (for Plugin.h) and
# OMPL, but deliberately does not link pathlab::planners.
cmake_minimum_required(VERSION 3.22)
project(pathlab_dlopen_planners LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(pathlab 0.1 REQUIRED)

add_executable(dlopen_planners dlopen_planners.cpp)
target_include_directories(dlopen_planners PRIVATE
  $<TARGET_PROPERTY:pathlab::planners,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(dlopen_planners PRIVATE ompl::ompl ${CMAKE_DL_LIBS})
# The installed library, used when no path is given on the command line.
target_compile_definitions(dlopen_planners PRIVATE
  PATHLAB_PLANNERS_LIBRARY="$<TARGET_FILE:pathlab::planners>")
