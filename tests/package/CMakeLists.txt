# find_package(pathlab) from an install prefix works (issue 2): install, build a consumer, run it.
add_test(NAME package.find_package_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package.find_package_consumer PROPERTIES LABELS package TIMEOUT 600 RUN_SERIAL TRUE)
