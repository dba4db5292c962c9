# Plugin fixtures for the run-time loading tests (issue 3). Each library lands in a folder of its own under
# build/test-plugins/, never in build/lib: PathLab's own library folder is searched automatically, and these
# must be found only where a test points PATHLAB_PLUGIN_PATH (or loadPlugin()) at them.
set(PATHLAB_TEST_PLUGIN_DIR ${PROJECT_BINARY_DIR}/test-plugins)

# pathlab_fixture_plugin(target output_name folder source...)
function(pathlab_fixture_plugin target output_name folder)
  add_library(${target} SHARED ${ARGN})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${output_name}
    LIBRARY_OUTPUT_DIRECTORY ${PATHLAB_TEST_PLUGIN_DIR}/${folder}
    # Only the entry point is exported, as a real plugin should do.
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  # Fail at link time, not at dlopen(), if a fixture uses a symbol it does not link. Not in sanitizer trees:
  # clang links the sanitizer runtime into executables only, so a shared library's hooks stay undefined
  # until it is loaded into one.
  if(NOT PATHLAB_SANITIZE)
    target_link_options(${target} PRIVATE LINKER:--no-undefined)
  endif()
  pathlab_set_warnings(${target})
endfunction()

# (a) A third-party plugin as someone outside PathLab would write it: PathLab's headers (Plugin.h) and OMPL,
# but no PathLab library linked.
pathlab_fixture_plugin(pathlab_fixture_thirdparty thirdparty_planner thirdparty StraightLine.cpp)
target_include_directories(pathlab_fixture_thirdparty PRIVATE
  $<TARGET_PROPERTY:pathlab_planners,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(pathlab_fixture_thirdparty PRIVATE ompl::ompl)

# (b) A shared library without the entry point. It links pathlab_planners on purpose: dlsym() on its handle
# would otherwise find pathlab_planners' own entry point through the dependency and take it for a plugin.
pathlab_fixture_plugin(pathlab_fixture_not_a_plugin not_a_plugin not_a_plugin NotAPlugin.cpp)
target_link_libraries(pathlab_fixture_not_a_plugin PRIVATE pathlab::planners)

# (c) A plugin built for another ABI version.
pathlab_fixture_plugin(pathlab_fixture_wrong_abi wrong_abi wrong_abi WrongAbi.cpp)
target_include_directories(pathlab_fixture_wrong_abi PRIVATE
  $<TARGET_PROPERTY:pathlab_planners,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(pathlab_fixture_wrong_abi PRIVATE ompl::ompl)

# (d) Plugins that break Plugin.h's rules (issue 16): a million planners and a NULL list, an entry point that throws,
# an allocator that throws, a planner name with a terminal escape sequence. One source, a variant each.
set(bad_plugins null_table:1 throwing_entry:2 throwing_allocator:3 escape_name:4)
set(bad_plugin_targets)
set(bad_plugin_definitions)
foreach(entry ${bad_plugins})
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 name)
  list(GET entry 1 variant)
  pathlab_fixture_plugin(pathlab_fixture_${name} ${name} ${name} BadPlugin.cpp)
  target_compile_definitions(pathlab_fixture_${name} PRIVATE BAD_PLUGIN_VARIANT=${variant})
  target_include_directories(pathlab_fixture_${name} PRIVATE
    $<TARGET_PROPERTY:pathlab_planners,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(pathlab_fixture_${name} PRIVATE ompl::ompl)
  list(APPEND bad_plugin_targets pathlab_fixture_${name})
  string(TOUPPER ${name} upper)
  list(APPEND bad_plugin_definitions PATHLAB_TEST_${upper}_PLUGIN="$<TARGET_FILE:pathlab_fixture_${name}>")
endforeach()

# (e) A plugin of this ABI version built against another OMPL (its descriptor says so).
pathlab_fixture_plugin(pathlab_fixture_wrong_ompl wrong_ompl wrong_ompl WrongOmpl.cpp)
target_include_directories(pathlab_fixture_wrong_ompl PRIVATE
  $<TARGET_PROPERTY:pathlab_planners,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(pathlab_fixture_wrong_ompl PRIVATE ompl::ompl)

set(PATHLAB_TEST_PLUGIN_TARGETS pathlab_fixture_thirdparty pathlab_fixture_not_a_plugin pathlab_fixture_wrong_abi
  pathlab_fixture_wrong_ompl ${bad_plugin_targets} PARENT_SCOPE)
# Paths handed to the tests as compile definitions (see tests/CMakeLists.txt).
set(PATHLAB_TEST_PLUGIN_DEFINITIONS
  PATHLAB_TEST_PLUGIN_DIR="${PATHLAB_TEST_PLUGIN_DIR}"
  PATHLAB_TEST_THIRDPARTY_PLUGIN="$<TARGET_FILE:pathlab_fixture_thirdparty>"
  PATHLAB_TEST_THIRDPARTY_PLUGIN_DIR="$<TARGET_FILE_DIR:pathlab_fixture_thirdparty>"
  PATHLAB_TEST_NOT_A_PLUGIN="$<TARGET_FILE:pathlab_fixture_not_a_plugin>"
  PATHLAB_TEST_NOT_A_PLUGIN_DIR="$<TARGET_FILE_DIR:pathlab_fixture_not_a_plugin>"
  PATHLAB_TEST_WRONG_ABI_PLUGIN="$<TARGET_FILE:pathlab_fixture_wrong_abi>"
  PATHLAB_TEST_WRONG_ABI_PLUGIN_DIR="$<TARGET_FILE_DIR:pathlab_fixture_wrong_abi>"
  PATHLAB_TEST_WRONG_OMPL_PLUGIN="$<TARGET_FILE:pathlab_fixture_wrong_ompl>"
  ${bad_plugin_definitions}
  PARENT_SCOPE)
