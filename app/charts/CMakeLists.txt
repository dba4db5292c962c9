# pathlab_charts: the Qt Charts plots shared by the desktop app (in a QChartView) and the CLI's reports
# (rendered offscreen, no display). Its API takes plain data (labels, colours, numbers), so it needs no
# pathlab::core: the caller picks metrics out of its results (STYLE.md section 1 allows core; we do not need it).
# Qt is PUBLIC because the API hands out QChart and takes QSize.
# The planner palette has no Qt: pictures (pathlab::view), plots and the GUI all colour a planner the same
# way, so it is its own small library, built with or without Qt.
add_library(pathlab_palette STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/Palette.cpp)
add_library(pathlab::palette ALIAS pathlab_palette)
target_include_directories(pathlab_palette PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
pathlab_set_warnings(pathlab_palette)
if(NOT PATHLAB_BUILD_GUI)
  return()
endif()

file(GLOB CHARTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM CHARTS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/Palette.cpp)
add_library(pathlab_charts STATIC ${CHARTS_SOURCES})
add_library(pathlab::charts ALIAS pathlab_charts)
set_target_properties(pathlab_charts PROPERTIES EXPORT_NAME charts)
target_include_directories(pathlab_charts
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pathlab_charts PUBLIC pathlab::palette Qt6::Charts Qt6::Widgets Qt6::Gui Qt6::Core)
pathlab_set_warnings(pathlab_charts)
