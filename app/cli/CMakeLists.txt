# `pathlab`: the headless command line (check, plan, ...).
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pathlab ${CLI_SOURCES})
target_link_libraries(pathlab PRIVATE pathlab::core CLI11::CLI11)
pathlab_set_warnings(pathlab)
install(TARGETS pathlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
