# libFuzzer harnesses (issue 6), built when PATHLAB_FUZZ=ON with clang in the ASan/UBSan tree
# (docs/sanitizers.md). One CTest test per harness, label `fuzz`, runs it for PATHLAB_FUZZ_SECONDS (the
# environment variable when set, else this cache variable) and fails on any crash, leak, hang or escaped
# exception.
if(NOT "address" IN_LIST _pathlab_sanitizers)
  message(FATAL_ERROR "PATHLAB_FUZZ=ON needs PATHLAB_SANITIZE with address (e.g. address,undefined): the "
    "harnesses only find memory errors under ASan, and the coverage hooks come with its runtime")
endif()
set(PATHLAB_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz test runs its harness (ctest -L fuzz)")

# Coverage feedback for the code under test. Only core is fuzzed; its instrumented objects also link into
# the ordinary tests of this tree, whose ASan runtime supplies the coverage hooks.
target_compile_options(pathlab_core PRIVATE -fsanitize=fuzzer-no-link)

# Seed corpus, copied from the checked-in scenes at configure time (no duplicates in the source tree).
set(corpus ${CMAKE_CURRENT_BINARY_DIR}/seeds)
file(REMOVE_RECURSE ${corpus})
file(GLOB_RECURSE scene_seeds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.yaml
  ${PATHLAB_TEST_DATA_DIR}/scenes/*.yaml)
file(GLOB_RECURSE moveit_seeds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.scene
  ${PATHLAB_TEST_DATA_DIR}/scenes/*.scene)
file(GLOB_RECURSE urdf_seeds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.urdf)
file(GLOB_RECURSE comparison_seeds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.cfg)
# Mesh seeds: the test meshes and the Panda's collision STLs (fuzz_mesh.cpp tells the formats apart by content).
file(GLOB mesh_seeds CONFIGURE_DEPENDS ${PATHLAB_TEST_DATA_DIR}/meshes/*.stl ${PATHLAB_TEST_DATA_DIR}/meshes/*.obj
  ${PATHLAB_TEST_DATA_DIR}/meshes/*.dae ${PROJECT_SOURCE_DIR}/scenes/robots/panda_description/meshes/collision/*.stl)
file(COPY ${scene_seeds} DESTINATION ${corpus}/scene)
file(COPY ${moveit_seeds} DESTINATION ${corpus}/moveit)
file(COPY ${urdf_seeds} DESTINATION ${corpus}/urdf)
file(COPY ${comparison_seeds} DESTINATION ${corpus}/comparison)
# Issue 16: run records and names have no files in scenes/; their seeds (and a comparison.cfg with [inputs]) are
# checked in under tests/fuzz/seeds/.
file(GLOB record_seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/record/*)
file(GLOB name_seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/names/*)
file(GLOB comparison_extra_seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/comparison/*)
file(COPY ${record_seeds} DESTINATION ${corpus}/record)
file(COPY ${name_seeds} DESTINATION ${corpus}/names)
file(COPY ${comparison_extra_seeds} DESTINATION ${corpus}/comparison)
file(COPY ${mesh_seeds} DESTINATION ${corpus}/mesh)

# name, longest input (bytes)
set(harnesses scene:16384 moveit:8192 urdf:32768 comparison:4096 record:8192 names:512 mesh:65536)
foreach(entry ${harnesses})
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 name)
  list(GET entry 1 max_len)
  set(target fuzz_${name})
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE pathlab::core)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE PATHLAB_FUZZ_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes/paper")
  pathlab_set_warnings(${target})
  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${target}> ${corpus}/${name}
            ${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${max_len} ${PATHLAB_FUZZ_SECONDS}
            ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 7200)
endforeach()
