# pathlab_charts: the Qt Charts plots shared by the desktop app (in a QChartView) and the CLI's reports
# (rendered offscreen, no display). Its API takes plain data (labels, colours, numbers), so it needs no
# pathlab::core: the caller picks metrics out of its results (STYLE.md section 1 allows core; we do not need it).
# Qt is PUBLIC because the API hands out QChart and takes QSize.
file(GLOB CHARTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pathlab_charts STATIC ${CHARTS_SOURCES})
add_library(pathlab::charts ALIAS pathlab_charts)
set_target_properties(pathlab_charts PROPERTIES EXPORT_NAME charts)
target_include_directories(pathlab_charts
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pathlab_charts PUBLIC Qt6::Charts Qt6::Widgets Qt6::Gui Qt6::Core)
pathlab_set_warnings(pathlab_charts)
