# GUI tests (QtTest, CTest label `gui`). Each test_*.cpp is one QtTest program linking the app's classes
# (pathlab_gui_lib). Programs that need no GL run on the offscreen platform; those that show the main window and
# its OpenGL viewport run under xvfb-run (Mesa llvmpipe gives GL 3.3+ core there), which CI has.
set(CMAKE_AUTOMOC ON)
find_program(XVFB_RUN xvfb-run)
file(GLOB GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${GUI_TESTS})
  get_filename_component(stem ${source} NAME_WE)
  add_executable(${stem} ${source})
  target_link_libraries(${stem} PRIVATE pathlab_gui_lib Qt6::Test)
  target_compile_definitions(${stem} PRIVATE
    PATHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PATHLAB_TEST_DATA_DIR="${PATHLAB_TEST_DATA_DIR}"
    PATHLAB_GUI_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output")
  pathlab_set_warnings(${stem})
  # The export test hands the exported folder to the real `pathlab merge`, which must read it as its own.
  target_compile_definitions(${stem} PRIVATE PATHLAB_CLI="$<TARGET_FILE:pathlab>")
  add_dependencies(${stem} pathlab)
  string(REPLACE "test_gui_" "gui." name ${stem})
  if(stem MATCHES "window|laptop")
    # Needs a display with OpenGL: a fresh Xvfb server per run (-a picks a free display number).
    if(NOT XVFB_RUN)
      message(FATAL_ERROR "xvfb-run is needed for the GUI tests (Debian package xvfb); or configure with -DPATHLAB_BUILD_GUI=OFF")
    endif()
    if(stem MATCHES "laptop")
      # The laptop screens of issue 19: 1280x720, and 1366x768 at 125 % scaling.
      add_test(NAME ${name}_1280x720 COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:${stem}>)
      set_tests_properties(${name}_1280x720 PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb" LABELS gui TIMEOUT 300)
      set(name ${name}_1366x768_scale125)
      add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1366x768x24" $<TARGET_FILE:${stem}>)
      set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_SCALE_FACTOR=1.25")
    else()
      add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${stem}>)
      set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
    endif()
  else()
    add_test(NAME ${name} COMMAND ${stem})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS gui TIMEOUT 300)
endforeach()
