# Precompiled headers, for build time only (CI runs three trees on two cores). OMPL's, Eigen's and GoogleTest's
# headers are most of a translation unit's compile time here: core/src/ComparisonRunner.cpp takes 9-11 s of CPU
# (GCC -O3), 5-6.5 s with these headers precompiled, and including them alone takes 5.7 s.
#
# PATHLAB_PCH defaults to ON with Clang (the sanitizer trees: docs/sanitizers.md) and OFF with GCC, whose -O3
# build is the tree CI checks warnings in: GCC 12 loses libstdc++'s system-header status for code that comes from
# a precompiled header and then reports its known false -Wstringop-overflow and -Warray-bounds in std::string. It
# is OFF, too, when a compiler launcher such as ccache is set: ccache cannot reuse objects across precompiled
# header builds, and a warm cache beats a PCH. Precompiled headers change no code: each file still includes what
# it uses (tests/architecture checks the includes as written).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(pathlab_pch_default ON)
else()
  set(pathlab_pch_default OFF)
endif()
option(PATHLAB_PCH "Precompile OMPL's, Eigen's and GoogleTest's headers (build time only)" ${pathlab_pch_default})

# What the planners library may see (OMPL, Eigen, the standard library: plugins/README.md).
set(PATHLAB_PCH_PLANNERS_HEADERS
  <algorithm> <functional> <memory> <string> <vector>
  <Eigen/Core>
  <ompl/base/Planner.h> <ompl/base/SpaceInformation.h> <ompl/geometric/PathGeometric.h>)
set(PATHLAB_PCH_CORE_HEADERS ${PATHLAB_PCH_PLANNERS_HEADERS} <Eigen/Geometry> <ompl/geometric/SimpleSetup.h>)
set(PATHLAB_PCH_TEST_HEADERS ${PATHLAB_PCH_CORE_HEADERS} <gtest/gtest.h>)

# pathlab_precompile_headers(TARGET HEADERS...): TARGET's sources compile with HEADERS precompiled.
function(pathlab_precompile_headers target)
  if(PATHLAB_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# pathlab_reuse_precompiled_headers(TARGET HOST): TARGET uses HOST's precompiled headers (one PCH for many test
# programs). HOST and TARGET must compile with the same flags and definitions, which the compilers check.
function(pathlab_reuse_precompiled_headers target host)
  if(PATHLAB_PCH)
    target_precompile_headers(${target} REUSE_FROM ${host})
  endif()
endfunction()
