# pathlab_render: the one OpenGL 3.3 core renderer of the GUI (inside a QOpenGLWidget) and the CLI (through
# an OSMesa context). It never creates a context: the context owner hands initialize() a getProcAddress.
# Links only the generated GL loader, Eigen and libpng (STYLE.md section 1).
include(${PROJECT_SOURCE_DIR}/cmake/Glad.cmake)
find_package(PNG REQUIRED)

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pathlab_render STATIC ${RENDER_SOURCES})
add_library(pathlab::render ALIAS pathlab_render)
set_target_properties(pathlab_render PROPERTIES EXPORT_NAME render)
target_include_directories(pathlab_render
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
pathlab_target_glad(pathlab_render)
target_link_libraries(pathlab_render PUBLIC Eigen3::Eigen PRIVATE PNG::PNG)
pathlab_set_warnings(pathlab_render)
