# Sources follow .clang-format (OMPL's style). clang-format 14 comes with the test set-up (scripts/lib.sh);
# a tree without it fails here rather than skipping the check.
find_program(PATHLAB_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(NOT PATHLAB_CLANG_FORMAT)
  set(PATHLAB_CLANG_FORMAT clang-format-14)
endif()
add_test(NAME format.sources COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PATHLAB_CLANG_FORMAT}
  ${PROJECT_SOURCE_DIR})
# The checker must catch an unformatted file, or the test above could never fail.
add_test(NAME format.catches_unformatted COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PATHLAB_CLANG_FORMAT}
  ${CMAKE_CURRENT_SOURCE_DIR}/fixture_unformatted)
set_tests_properties(format.catches_unformatted PROPERTIES
  PASS_REGULAR_EXPRESSION "format: 1 of 1 files are not formatted[^\n]*\n  \\./Bad\\.cpp")
set_tests_properties(format.sources format.catches_unformatted PROPERTIES LABELS format)
