add_test(NAME architecture.include_rules
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.sh ${PROJECT_SOURCE_DIR})
# The checker itself must catch a violation of each rule and refuse a wrong root, or the test above could never
# fail.
add_test(NAME architecture.include_rules_catch_violation
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_includes_selftest.sh ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.sh
  ${CMAKE_CURRENT_SOURCE_DIR}/fixture_violation)
set_tests_properties(architecture.include_rules architecture.include_rules_catch_violation
  PROPERTIES LABELS architecture)
