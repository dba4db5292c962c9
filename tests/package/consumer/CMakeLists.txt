# A program outside PathLab that finds the installed package, as a user's project would.
cmake_minimum_required(VERSION 3.22)
project(pathlab_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(pathlab 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pathlab::core pathlab::planners)
