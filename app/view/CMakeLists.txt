# pathlab_view: turns core's scenes, robot states and paths into the renderer's scene description. Shared by
# the CLI (pictures through OSMesa) and the desktop app (the 3D viewport), so both draw the same picture.
file(GLOB VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pathlab_view STATIC ${VIEW_SOURCES})
add_library(pathlab::view ALIAS pathlab_view)
target_include_directories(pathlab_view PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(pathlab_view PUBLIC pathlab::core pathlab::render PRIVATE pathlab::palette)
pathlab_set_warnings(pathlab_view)
