# Google Benchmark programs: every bench/bench_*.cpp is one program (speed is measured here, never in tests).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${BENCH_SOURCES})
  get_filename_component(stem ${source} NAME_WE)
  add_executable(${stem} ${source})
  target_link_libraries(${stem} PRIVATE pathlab::core benchmark::benchmark CLI11::CLI11)
  target_compile_definitions(${stem} PRIVATE PATHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

if(PATHLAB_BUILD_TESTS)
  # bench_astar_arm's bad input: a message naming the file or option and a non-zero exit, not std::terminate.
  add_test(NAME bench.astar_arm_missing_scene COMMAND bench_astar_arm --runs 1 no_such_scene.yaml)
  set_tests_properties(bench.astar_arm_missing_scene PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "bench_astar_arm: no_such_scene.yaml: cannot open scene file: no such file"
    FAIL_REGULAR_EXPRESSION "terminate called")
  add_test(NAME bench.astar_arm_missing_scene_exit COMMAND bench_astar_arm --runs 1 no_such_scene.yaml)
  set_tests_properties(bench.astar_arm_missing_scene_exit PROPERTIES LABELS cli WILL_FAIL TRUE)
  add_test(NAME bench.astar_arm_bad_number COMMAND bench_astar_arm --runs 5x)
  set_tests_properties(bench.astar_arm_bad_number PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "--runs: expected a number in \\[1, 1e\\+06\\], got '5x'")
  add_test(NAME bench.astar_arm_unknown_option COMMAND bench_astar_arm --bogus)
  set_tests_properties(bench.astar_arm_unknown_option PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "The following argument was not expected: --bogus")
  add_test(NAME bench.astar_arm_bad_param COMMAND bench_astar_arm --param AStar.weight)
  set_tests_properties(bench.astar_arm_bad_param PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "--param: wants PLANNER.NAME=VALUE, got 'AStar.weight'")
endif()

# Soak: many plans in one process, RSS at start, after warm-up and at the end (issue 6). Not a Google
# Benchmark program; `soak --plans 10000` by hand, a short version as the CTest test below.
add_executable(soak soak.cpp)
target_link_libraries(soak PRIVATE pathlab::core CLI11::CLI11)
target_compile_definitions(soak PRIVATE PATHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pathlab_set_warnings(soak)
if(PATHLAB_BUILD_TESTS)
  # 390 plans, 10 ms each: every planner on every scene at least once before the measurement starts. SST,
  # LazyPRM(star) and SORRTstar are left out: OMPL 1.5.2 leaks states in them (see soak.cpp).
  add_test(NAME soak.rss_flat COMMAND soak --plans 780 --warmup 390 --time 0.01
                                   --skip SST,LazyPRM,LazyPRMstar,SORRTstar --max-growth-mib 1
                                   --max-heap-growth-mib 0.25)
  set_tests_properties(soak.rss_flat PROPERTIES LABELS soak TIMEOUT 300)
  # Bad options: a message naming the option and what it got, and a non-zero exit (CLI11's codes).
  add_test(NAME soak.unknown_option COMMAND soak --bogus)
  set_tests_properties(soak.unknown_option PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "The following argument was not expected: --bogus")
  add_test(NAME soak.bad_time COMMAND soak --time nan)
  set_tests_properties(soak.bad_time PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "--time: expected a number in \\[1e-06, 3600\\], got 'nan'")
  add_test(NAME soak.warmup_not_below_plans COMMAND soak --plans 5 --warmup 5)
  set_tests_properties(soak.warmup_not_below_plans PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "--warmup: must be less than --plans \\(5\\), got 5")
  add_test(NAME soak.unknown_planner COMMAND soak --skip RRT,NoSuchPlanner)
  set_tests_properties(soak.unknown_planner PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "--skip: no planner named 'NoSuchPlanner'")
  add_test(NAME soak.bad_option_exit COMMAND soak --plans 0)
  set_tests_properties(soak.bad_option_exit PROPERTIES LABELS cli WILL_FAIL TRUE)
endif()
