# Every tests/<label>/test_*.cpp is one GoogleTest program; its tests carry the folder name as CTest label
# (`ctest -L core`). Test data lives in tests/data (sources noted in tests/data/README.md).
set(PATHLAB_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(pathlab_add_gtest source label)
  get_filename_component(stem ${source} NAME_WE)
  add_executable(${stem} ${source})
  target_link_libraries(${stem} PRIVATE GTest::gtest GTest::gtest_main ${ARGN})
  target_compile_definitions(${stem} PRIVATE
    PATHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PATHLAB_TEST_DATA_DIR="${PATHLAB_TEST_DATA_DIR}"
    PATHLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  pathlab_set_warnings(${stem})
  # Latency tests (cancel within 50 ms) measure the planner, not the other tests sharing a 2-core machine.
  set(serial FALSE)
  if(stem IN_LIST PATHLAB_SERIAL_TEST_PROGRAMS)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${stem} PROPERTIES LABELS ${label} RUN_SERIAL ${serial} DISCOVERY_TIMEOUT 60)
endfunction()
set(PATHLAB_SERIAL_TEST_PROGRAMS test_cancel)

file(GLOB CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/test_*.cpp)
foreach(t ${CORE_TESTS})
  get_filename_component(stem ${t} NAME_WE)
  if(stem STREQUAL "test_concurrency")
    # Labels `core` and `concurrency` (the ThreadSanitizer build runs the tests that plan from several threads
    # by the latter). gtest_discover_tests() cannot pass a list of labels (CMake 3.25 splits it into separate
    # arguments), so the whole program is one CTest test here.
    add_executable(${stem} ${t})
    target_link_libraries(${stem} PRIVATE GTest::gtest GTest::gtest_main pathlab::core)
    target_compile_definitions(${stem} PRIVATE PATHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    pathlab_set_warnings(${stem})
    add_test(NAME concurrency.eight_threads COMMAND ${stem})
    set_tests_properties(concurrency.eight_threads PROPERTIES LABELS "core;concurrency" TIMEOUT 300)
  else()
    pathlab_add_gtest(${t} core pathlab::core)
  endif()
endforeach()

file(GLOB PLANNER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/planners/test_*.cpp)
foreach(t ${PLANNER_TESTS})
  # Planner tests use only OMPL and the plugin library, as a third-party OMPL program would.
  pathlab_add_gtest(${t} planners pathlab::planners)
endforeach()

file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp)
foreach(t ${CLI_TESTS})
  pathlab_add_gtest(${t} cli pathlab::core)
  get_filename_component(stem ${t} NAME_WE)
  # CLI tests run the real `pathlab` binary as a user would.
  target_compile_definitions(${stem} PRIVATE PATHLAB_CLI="$<TARGET_FILE:pathlab>")
  add_dependencies(${stem} pathlab)
endforeach()

add_subdirectory(architecture)
add_subdirectory(package)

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
