include_guard(GLOBAL)
# pathlab_set_warnings(target): the project's warning set; errors when PATHLAB_WERROR is on (CI).
function(pathlab_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${PATHLAB_WERROR}>:-Werror>)
endfunction()
