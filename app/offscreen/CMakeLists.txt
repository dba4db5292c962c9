# pathlab_offscreen: a headless OpenGL context (OSMesa, Mesa's llvmpipe) for the CLI and the render tests.
# Links only OSMesa (STYLE.md section 1): no Qt, no core, no renderer, and never libGL, whose dispatch would
# send GL calls to a different implementation than the OSMesa context.
#
# OSMesa is required, not optional: without it the CLI cannot render and the image tests must fail, not skip.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)

add_library(pathlab_offscreen STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/OffscreenContext.cpp)
add_library(pathlab::offscreen ALIAS pathlab_offscreen)
set_target_properties(pathlab_offscreen PROPERTIES EXPORT_NAME offscreen)
target_include_directories(pathlab_offscreen PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(pathlab_offscreen PRIVATE PkgConfig::OSMesa)
pathlab_set_warnings(pathlab_offscreen)
