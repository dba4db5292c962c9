include_guard(GLOBAL)
# Sanitizer and fuzzing builds (docs/sanitizers.md).
#
# PATHLAB_SANITIZE is a comma-separated -fsanitize= list applied to every target of the tree (compile and
# link), e.g. `address,undefined` or `thread`. Debian's OMPL, Boost, FCL, yaml-cpp and Qt are not
# instrumented: ASan and UBSan still check all of our code; TSan misses races inside those libraries and needs
# tests/sanitizers/tsan.supp for reports whose every frame is in them.
#
# PATHLAB_FUZZ builds the libFuzzer harnesses of tests/fuzz (clang only). The code under test gets
# -fsanitize=fuzzer-no-link (coverage feedback); the harness links -fsanitize=fuzzer.
set(PATHLAB_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined or thread (empty: none)")
# Time bounds in tests are multiplied by this (tests/CMakeLists.txt): sanitized code runs 3-15 times slower.
set(PATHLAB_TEST_TIME_SCALE 1)
option(PATHLAB_FUZZ "Build the libFuzzer harnesses in tests/fuzz (needs clang)" OFF)

if(PATHLAB_SANITIZE)
  string(REPLACE "," ";" _pathlab_sanitizers "${PATHLAB_SANITIZE}")
  foreach(s ${_pathlab_sanitizers})
    if(NOT s MATCHES "^(address|undefined|thread|leak)$")
      message(FATAL_ERROR "PATHLAB_SANITIZE: unknown sanitizer '${s}' in '${PATHLAB_SANITIZE}' "
        "(known: address, undefined, thread, leak; e.g. -DPATHLAB_SANITIZE=address,undefined)")
    endif()
  endforeach()
  if("thread" IN_LIST _pathlab_sanitizers AND "address" IN_LIST _pathlab_sanitizers)
    message(FATAL_ERROR "PATHLAB_SANITIZE: thread and address cannot be combined; configure two trees")
  endif()
  set(PATHLAB_TEST_TIME_SCALE 10)
  # Frame pointers and line tables: readable reports at any optimisation level.
  add_compile_options(-fsanitize=${PATHLAB_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${PATHLAB_SANITIZE})
  if("undefined" IN_LIST _pathlab_sanitizers)
    # A UBSan finding aborts the test instead of printing and going on, so it fails CTest.
    add_compile_options(-fno-sanitize-recover=all)
  endif()
endif()

if(PATHLAB_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PATHLAB_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
    "-DCMAKE_C_COMPILER=clang")
endif()
