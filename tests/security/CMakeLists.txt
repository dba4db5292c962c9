# Security checks of the built artefacts (issue 16).
set(PATHLAB_RUNPATH_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check_runpath.sh)
add_test(NAME security.runpath_build_tree
  COMMAND ${PATHLAB_RUNPATH_CHECK} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
add_test(NAME security.runpath_installed
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_installed_runpath.sh ${PROJECT_BINARY_DIR} ${PATHLAB_RUNPATH_CHECK})
# The checker must catch what CMake's install-time padding produced before (empty entries) and a relative entry.
add_library(pathlab_fixture_bad_runpath SHARED fixture_bad_runpath.cpp)
set_target_properties(pathlab_fixture_bad_runpath PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/test-fixtures/bad-runpath
  BUILD_WITH_INSTALL_RPATH OFF SKIP_BUILD_RPATH ON)
target_link_options(pathlab_fixture_bad_runpath PRIVATE "LINKER:--enable-new-dtags,-rpath,/usr/lib::lib")
add_test(NAME security.runpath_catches_bad_entries
  COMMAND ${PATHLAB_RUNPATH_CHECK} ${PROJECT_BINARY_DIR}/test-fixtures/bad-runpath)
set_tests_properties(security.runpath_catches_bad_entries PROPERTIES
  PASS_REGULAR_EXPRESSION "entry '' in \\[/usr/lib::lib\\][^\n]*\n[^\n]*entry 'lib' in \\[/usr/lib::lib\\]")
set_tests_properties(security.runpath_build_tree security.runpath_installed security.runpath_catches_bad_entries
  PROPERTIES LABELS security)
set_tests_properties(security.runpath_installed PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)
