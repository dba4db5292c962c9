# pathlab-gui: the Qt 6 desktop app (issue 5). Widgets wired to the core; no algorithm lives here.
# Everything but main() is the static library pathlab_gui_lib, so the QtTest suite (tests/gui) drives the same
# classes without clicking pixels. It links pathlab::render through Qt's GL context, never pathlab::offscreen
# (Qt's GUI module links libOpenGL, which must not share a process with OSMesa).
set(CMAKE_AUTOMOC ON)
file(GLOB GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM GUI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(pathlab_gui_lib STATIC ${GUI_SOURCES})
target_include_directories(pathlab_gui_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pathlab_gui_lib PUBLIC pathlab::core pathlab::view pathlab::render pathlab::charts
  Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts)
# A build-tree binary finds the paper scenes in the source tree; an installed one in share/pathlab/scenes.
target_compile_definitions(pathlab_gui_lib PRIVATE PATHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pathlab_set_warnings(pathlab_gui_lib)

add_executable(pathlab-gui main.cpp)
target_link_libraries(pathlab-gui PRIVATE pathlab_gui_lib)
pathlab_set_warnings(pathlab-gui)
install(TARGETS pathlab-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
