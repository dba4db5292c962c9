# Installs the exported targets and a package config, so `find_package(pathlab)` gives
# pathlab::planners and pathlab::core from an install prefix. One export set per component: `COMPONENTS planners`
# loads pathlabPlannersTargets.cmake only and needs OMPL and Eigen only (cmake/pathlabConfig.cmake.in).
include(CMakePackageConfigHelpers)
set(PATHLAB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pathlab)
install(EXPORT pathlabPlannersTargets NAMESPACE pathlab:: DESTINATION ${PATHLAB_CMAKE_DIR})
install(EXPORT pathlabCoreTargets NAMESPACE pathlab:: DESTINATION ${PATHLAB_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pathlabConfig.cmake.in
  ${PROJECT_BINARY_DIR}/pathlabConfig.cmake INSTALL_DESTINATION ${PATHLAB_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pathlabConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pathlabConfig.cmake ${PROJECT_BINARY_DIR}/pathlabConfigVersion.cmake
  DESTINATION ${PATHLAB_CMAKE_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pathlab/scenes)
