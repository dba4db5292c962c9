# Loads libpathlab_planners.so at run time with dlopen() and allocates its planners by name, as a host
# program that knows nothing of PathLab at build time would. It uses PathLab's headers (for Plugin.h) and
# OMPL, but deliberately does not link pathlab::planners.
cmake_minimum_required(VERSION 3.22)
project(pathlab_dlopen_planners LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(pathlab 0.1 REQUIRED COMPONENTS planners)  # OMPL and Eigen only: no FCL, urdfdom, yaml-cpp

add_executable(dlopen_planners dlopen_planners.cpp)
target_include_directories(dlopen_planners PRIVATE
  $<TARGET_PROPERTY:pathlab::planners,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(dlopen_planners PRIVATE ompl::ompl ${CMAKE_DL_LIBS})
# The library used when no path is given on the command line. Installed to a standard prefix (its folder is one the
# linker searches by default: /usr/lib/x86_64-linux-gnu, /usr/local/lib, ...), it is named by its soname
# (libpathlab_planners.so.0), which dlopen() finds as the dynamic loader finds any system library, so the program
# keeps working when the library is upgraded or moved between standard folders. Elsewhere (a private prefix) the
# full path of the package's library is built in.
get_target_property(pathlab_planners_location pathlab::planners LOCATION)
get_filename_component(pathlab_planners_dir "${pathlab_planners_location}" DIRECTORY)
set(DLOPEN_PLANNERS_LOADER_DIRS "" CACHE STRING
  "Folders this machine's dynamic loader searches besides the standard ones (from /etc/ld.so.conf)")
set(pathlab_standard_dirs ${CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES} ${CMAKE_PLATFORM_IMPLICIT_LINK_DIRECTORIES}
  /usr/local/lib /usr/lib /lib ${DLOPEN_PLANNERS_LOADER_DIRS})
set(pathlab_planners_by_soname FALSE)
foreach(dir IN LISTS pathlab_standard_dirs)
  get_filename_component(dir "${dir}" REALPATH)
  get_filename_component(real_planners_dir "${pathlab_planners_dir}" REALPATH)
  if(dir STREQUAL real_planners_dir)
    set(pathlab_planners_by_soname TRUE)
  endif()
endforeach()
if(pathlab_planners_by_soname)
  target_compile_definitions(dlopen_planners PRIVATE
    PATHLAB_PLANNERS_LIBRARY="$<TARGET_SONAME_FILE_NAME:pathlab::planners>")
else()
  target_compile_definitions(dlopen_planners PRIVATE
    PATHLAB_PLANNERS_LIBRARY="$<TARGET_FILE:pathlab::planners>")
endif()
message(STATUS "dlopen_planners loads ${pathlab_planners_location} "
  "(by soname: ${pathlab_planners_by_soname})")
