# Every tests/<label>/test_*.cpp is one GoogleTest program; its tests carry the folder name as CTest label
# (`ctest -L core`). Test data lives in tests/data (sources noted in tests/data/README.md).
set(PATHLAB_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# The compile definitions every test program gets.
function(pathlab_test_definitions target)
  target_compile_definitions(${target} PRIVATE
    PATHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PATHLAB_TEST_DATA_DIR="${PATHLAB_TEST_DATA_DIR}"
    PATHLAB_BINARY_DIR="${PROJECT_BINARY_DIR}"
    # Tests with time bounds (a planner's reaction to its termination condition, a median solve time) multiply
    # them by this: sanitizers make code 3-15 times slower, which is not what those tests are about.
    PATHLAB_TEST_TIME_SCALE=${PATHLAB_TEST_TIME_SCALE})
endfunction()

# One set of precompiled headers (cmake/PrecompiledHeaders.cmake) for the core, planners and CLI test programs,
# built by this never-run program with the same flags and definitions as theirs.
add_executable(pathlab_test_pch EXCLUDE_FROM_ALL pch_host.cpp)
target_link_libraries(pathlab_test_pch PRIVATE GTest::gtest GTest::gtest_main pathlab::core)
pathlab_test_definitions(pathlab_test_pch)
pathlab_set_warnings(pathlab_test_pch)
pathlab_precompile_headers(pathlab_test_pch ${PATHLAB_PCH_TEST_HEADERS})

function(pathlab_add_gtest source label)
  get_filename_component(stem ${source} NAME_WE)
  add_executable(${stem} ${source})
  target_link_libraries(${stem} PRIVATE GTest::gtest GTest::gtest_main ${ARGN})
  pathlab_test_definitions(${stem})
  pathlab_set_warnings(${stem})
  if(label MATCHES "^(core|planners|cli)$")
    pathlab_reuse_precompiled_headers(${stem} pathlab_test_pch)
  endif()
  # Latency tests (cancel within 50 ms) measure the planner, not the other tests sharing a 2-core machine.
  set(serial FALSE)
  if(stem IN_LIST PATHLAB_SERIAL_TEST_PROGRAMS)
    set(serial TRUE)
  endif()
  # Tests that plan or check collisions from several threads also carry the label `concurrency`: every test of
  # PATHLAB_CONCURRENCY_PROGRAMS and, elsewhere, the tests whose names match PATHLAB_CONCURRENCY_FILTER. The
  # ThreadSanitizer tree (docs/sanitizers.md) builds those programs and runs `ctest -L concurrency`.
  set(filter "${PATHLAB_CONCURRENCY_FILTER}")
  if(stem IN_LIST PATHLAB_CONCURRENCY_PROGRAMS)
    set(filter "*")
  else()
    gtest_discover_tests(${stem} TEST_FILTER "-${filter}" PROPERTIES LABELS ${label} RUN_SERIAL ${serial}
      DISCOVERY_TIMEOUT 60)
  endif()
  gtest_discover_tests(${stem} TEST_FILTER "${filter}" TEST_LIST pathlab_concurrency_${stem}
    PROPERTIES LABELS ${label} RUN_SERIAL ${serial} DISCOVERY_TIMEOUT 60)
  # gtest_discover_tests() cannot pass a list-valued property: a script run after its test list is read
  # gives those tests both labels.
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${stem}_concurrency_labels.cmake)
  file(WRITE ${script} "if(pathlab_concurrency_${stem})\n"
    "  set_tests_properties(\${pathlab_concurrency_${stem}} PROPERTIES LABELS \"${label};concurrency\")\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()
set(PATHLAB_SERIAL_TEST_PROGRAMS test_cancel test_timed_solve)

# GoogleTest filter of the multi-threaded tests in the other programs: name such a test ...Thread...,
# ...Concurrent... or ...Jobs... and the TSan tree runs it.
set(PATHLAB_CONCURRENCY_FILTER "*Concurren*:*Thread*:*Jobs*")
set(PATHLAB_CONCURRENCY_PROGRAMS test_concurrency)
# The programs holding such tests: what the TSan tree builds (scripts/lib.sh, pathlab_sanitizer_builds).
set(PATHLAB_CONCURRENCY_TARGETS test_concurrency test_collision test_kinematics test_problem test_compare)

file(GLOB CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/test_*.cpp)
foreach(t ${CORE_TESTS})
  pathlab_add_gtest(${t} core pathlab::core)
endforeach()
# These build FCL objects of their own to compare with core's checker (core links FCL privately).
target_link_libraries(test_collision PRIVATE fcl)
target_link_libraries(test_robot_model PRIVATE fcl)

file(GLOB PLANNER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/planners/test_*.cpp)
foreach(t ${PLANNER_TESTS})
  # Planner tests use only OMPL and the plugin library, as a third-party OMPL program would.
  pathlab_add_gtest(${t} planners pathlab::planners)
endforeach()
# White-box tests of the searches' private motion check and state arena (plugins/src/search/, included as
# "search/..."), ...
target_include_directories(test_dense_motion_check PRIVATE ${PROJECT_SOURCE_DIR}/plugins/src)
target_include_directories(test_state_arena PRIVATE ${PROJECT_SOURCE_DIR}/plugins/src)
# ... and of the guarded solve() edge, whose functions the library does not export: compiled in.
target_include_directories(test_solve_guard PRIVATE ${PROJECT_SOURCE_DIR}/plugins/src)
target_sources(test_solve_guard PRIVATE ${PROJECT_SOURCE_DIR}/plugins/src/SolveGuard.cpp)

file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp)
foreach(t ${CLI_TESTS})
  pathlab_add_gtest(${t} cli pathlab::core)
  get_filename_component(stem ${t} NAME_WE)
  # CLI tests run the real `pathlab` binary as a user would.
  target_compile_definitions(${stem} PRIVATE PATHLAB_CLI="$<TARGET_FILE:pathlab>")
  add_dependencies(${stem} pathlab)
endforeach()

add_subdirectory(architecture)
add_subdirectory(format)
add_subdirectory(security)
add_subdirectory(package)
add_subdirectory(cluster)

# Plugin fixtures (issue 3): a third-party plugin, a library without the entry point and one with the wrong
# ABI, each in its own folder under build/test-plugins/. The registry and contract tests load them from there.
add_subdirectory(plugins)
foreach(t test_planner_registry test_planner_contract test_robustness)
  if(TARGET ${t})
    target_compile_definitions(${t} PRIVATE ${PATHLAB_TEST_PLUGIN_DEFINITIONS})
    add_dependencies(${t} ${PATHLAB_TEST_PLUGIN_TARGETS})
  endif()
endforeach()
add_subdirectory(render)
if(PATHLAB_BUILD_GUI)
  add_subdirectory(charts)
  add_subdirectory(gui)
endif()

# `cmake --build B --target pathlab_concurrency_tests`: just the programs with multi-threaded tests (the TSan tree).
add_custom_target(pathlab_concurrency_tests)
foreach(t ${PATHLAB_CONCURRENCY_TARGETS})
  if(TARGET ${t})
    add_dependencies(pathlab_concurrency_tests ${t})
  endif()
endforeach()
if(PATHLAB_FUZZ)
  add_subdirectory(fuzz)
endif()

# clang-tidy over core/, plugins/ and app/ with the checked-in .clang-tidy, through this tree's
# compile_commands.json (label `tidy`). Only in clang trees: GCC's flags in the compile commands are not
# clang's, so a GCC tree would report flag errors instead of code findings.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  find_program(PATHLAB_RUN_CLANG_TIDY NAMES run-clang-tidy run-clang-tidy-14 DOC "clang-tidy driver (Debian clang-tidy)")
  find_program(PATHLAB_CLANG_TIDY NAMES clang-tidy clang-tidy-14 DOC "clang-tidy (Debian clang-tidy)")
  if(PATHLAB_RUN_CLANG_TIDY AND PATHLAB_CLANG_TIDY)
    add_test(NAME tidy.core_plugins_app
      COMMAND ${PATHLAB_RUN_CLANG_TIDY} -clang-tidy-binary ${PATHLAB_CLANG_TIDY} -p ${PROJECT_BINARY_DIR}
              -j 2 -quiet "^${PROJECT_SOURCE_DIR}/(core|plugins|app)/")
    set_tests_properties(tidy.core_plugins_app PROPERTIES LABELS tidy TIMEOUT 1800)
  else()
    message(STATUS "clang-tidy not found: no `tidy` test (install Debian's clang-tidy)")
  endif()
endif()
