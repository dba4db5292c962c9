# find_package(pathlab) from an install prefix works (issue 2): install, build a consumer, run it.
add_test(NAME package.find_package_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package.find_package_consumer PROPERTIES LABELS package TIMEOUT 600 RUN_SERIAL TRUE)
# The examples build against an installed PathLab and run (issue 3): plan2d links pathlab::planners,
# dlopen_planners loads the library at run time. Its own temporary prefix, independent of the consumer test.
add_test(NAME package.examples
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_examples.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package.examples PROPERTIES LABELS package TIMEOUT 900 RUN_SERIAL TRUE)
# The planners need only OMPL and Eigen (issue 18): `COMPONENTS planners` with FCL, urdfdom and yaml-cpp hidden
# from CMake, the pkg-config file, and the dlopen example naming the library by its soname.
add_test(NAME package.planners_only
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_planners_only.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package.planners_only PROPERTIES LABELS package TIMEOUT 900 RUN_SERIAL TRUE)
