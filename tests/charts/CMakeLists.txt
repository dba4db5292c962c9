# pathlab::charts tests (label `charts`). They need no display: QT_QPA_PLATFORM is set empty, so the tests also
# exercise ensureApplication() choosing the offscreen platform by itself, as the CLI relies on.
add_executable(test_charts test_charts.cpp)
target_link_libraries(test_charts PRIVATE pathlab::charts GTest::gtest GTest::gtest_main)
# The PNGs the tests write stay here for a look (and as CI artefacts).
target_compile_definitions(test_charts PRIVATE PATHLAB_CHARTS_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output")
pathlab_set_warnings(test_charts)
gtest_discover_tests(test_charts
  PROPERTIES LABELS charts ENVIRONMENT "QT_QPA_PLATFORM=" DISCOVERY_TIMEOUT 60)
