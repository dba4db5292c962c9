# Render tests (label `render`): GoogleTest programs drawing through OSMesa at 320x240 and comparing with the
# baselines in baselines/ (STYLE.md section 7). `PATHLAB_UPDATE_BASELINES=1 ctest -L render` rewrites the
# baselines that changed; failures leave <name>.actual.png and <name>.diff.png in the build tree's
# tests/render/output. Nothing here skips: without OSMesa configuration already fails (app/offscreen), and a
# context that cannot be created at run time fails the tests.
set(PATHLAB_RENDER_OUTPUT_DIR ${PROJECT_BINARY_DIR}/tests/render/output)

file(GLOB RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(RENDER_TEST_TARGETS)
foreach(t ${RENDER_TESTS})
  pathlab_add_gtest(${t} render pathlab::render pathlab::offscreen)
  get_filename_component(stem ${t} NAME_WE)
  target_compile_definitions(${stem} PRIVATE
    PATHLAB_RENDER_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
    PATHLAB_RENDER_OUTPUT_DIR="${PATHLAB_RENDER_OUTPUT_DIR}")
  list(APPEND RENDER_TEST_TARGETS ${stem})
endforeach()
# The Panda baselines draw a real problem through the view layer (makeRenderScene), meshes and all.
target_link_libraries(test_render_panda PRIVATE pathlab::view pathlab::core)

# A program that draws through OSMesa must not also load libGL (STYLE.md section 1): libGL's dispatch would
# route GL calls away from the OSMesa context. Checked with ldd on every render test and on the CLI.
set(NO_LIBGL_BINARIES)
foreach(stem ${RENDER_TEST_TARGETS})
  list(APPEND NO_LIBGL_BINARIES $<TARGET_FILE:${stem}>)
endforeach()
add_test(NAME render.no_libgl COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_no_libgl.sh ${NO_LIBGL_BINARIES})
set_tests_properties(render.no_libgl PROPERTIES LABELS render)
# The CLI renders through OSMesa too; a separate test so a CLI link problem is named as such.
if(TARGET pathlab)
  add_test(NAME render.cli_no_libgl COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_no_libgl.sh $<TARGET_FILE:pathlab>)
  set_tests_properties(render.cli_no_libgl PROPERTIES LABELS "render;cli")
endif()
