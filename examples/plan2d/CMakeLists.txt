# A stand-alone OMPL program using PathLab's planners from an installed package, as any OMPL user would:
#   cmake -S examples/plan2d -B build-plan2d -DCMAKE_PREFIX_PATH=<pathlab install prefix>
cmake_minimum_required(VERSION 3.22)
project(pathlab_plan2d LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(pathlab 0.1 REQUIRED COMPONENTS planners)  # OMPL and Eigen only: no FCL, urdfdom, yaml-cpp

add_executable(plan2d plan2d.cpp)
# pathlab::planners brings OMPL and Eigen with it; nothing else of PathLab is needed.
target_link_libraries(plan2d PRIVATE pathlab::planners)
