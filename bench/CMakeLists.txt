# Google Benchmark programs: every bench/bench_*.cpp is one program (speed is measured here, never in tests).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${BENCH_SOURCES})
  get_filename_component(stem ${source} NAME_WE)
  add_executable(${stem} ${source})
  target_link_libraries(${stem} PRIVATE pathlab::core benchmark::benchmark)
  target_compile_definitions(${stem} PRIVATE PATHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
