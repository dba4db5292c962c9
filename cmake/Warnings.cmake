include_guard(GLOBAL)
# pathlab_set_warnings(target): the project's warning set; errors when PATHLAB_WERROR is on (CI).
# -Wno-restrict: GCC 12 reports false -Wrestrict positives inside libstdc++ for `"literal" + std::string`
# (GCC bug 105329, fixed in GCC 13); with -Werror it would reject correct code.
function(pathlab_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
    $<$<BOOL:${PATHLAB_WERROR}>:-Werror>)
endfunction()
