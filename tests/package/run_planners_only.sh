#!/usr/bin/env bash
# The planners as a package that needs only OMPL and Eigen (issue 18). Installs the built tree to a temporary
# prefix, then, with FCL, urdfdom and yaml-cpp hidden from CMake (CMAKE_DISABLE_FIND_PACKAGE_*: as on a machine
# without their development packages):
# - asking for COMPONENTS core fails to configure (the hiding works), COMPONENTS planners configures;
# - examples/plan2d builds against `COMPONENTS planners` and runs;
# - examples/plan2d builds with `pkg-config --cflags --libs pathlab-planners` alone and runs;
# - examples/dlopen_planners, told that the prefix's library folder is one the loader searches, names the library
#   by its soname (not its path) and finds it.
# Usage: run_planners_only.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"; src="$2"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
libdir=""
for d in lib lib64 lib/x86_64-linux-gnu; do
  [[ -f "$prefix/$d/cmake/pathlab/pathlabConfig.cmake" ]] && libdir="$prefix/$d"
done
[[ -n "$libdir" ]] || { echo "no pathlabConfig.cmake under $prefix"; exit 1; }
hide=(-DCMAKE_DISABLE_FIND_PACKAGE_fcl=TRUE -DCMAKE_DISABLE_FIND_PACKAGE_urdfdom=TRUE
      -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=TRUE)

# A consumer asking for one component.
probe() {
  mkdir -p "$work/probe-$1"
  cat >"$work/probe-$1/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.22)
project(probe LANGUAGES CXX)
find_package(pathlab 0.1 REQUIRED COMPONENTS $1)
CMAKE
  cmake -S "$work/probe-$1" -B "$work/probe-$1/build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" "${hide[@]}" \
    >"$work/probe-$1.log" 2>&1
}
if probe core; then
  echo "COMPONENTS core configured with FCL, urdfdom and yaml-cpp hidden: the hiding does not work"; exit 1
fi
grep -q "fcl" "$work/probe-core.log" || { cat "$work/probe-core.log"; exit 1; }
probe planners || { cat "$work/probe-planners.log"; echo "COMPONENTS planners failed to configure"; exit 1; }
if probe bogus; then echo "an unknown component configured"; exit 1; fi
grep -q "pathlab has no component 'bogus'" "$work/probe-bogus.log" || { cat "$work/probe-bogus.log"; exit 1; }

echo "== plan2d (CMake, COMPONENTS planners)"
cmake -S "$src/examples/plan2d" -B "$work/plan2d" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" "${hide[@]}" >/dev/null
cmake --build "$work/plan2d" >/dev/null
"$work/plan2d/plan2d"

echo "== plan2d (pkg-config pathlab-planners)"
[[ -f "$libdir/pkgconfig/pathlab-planners.pc" ]] || { echo "missing $libdir/pkgconfig/pathlab-planners.pc"; exit 1; }
cflags=$(PKG_CONFIG_PATH="$libdir/pkgconfig" pkg-config --cflags pathlab-planners)
libs=$(PKG_CONFIG_PATH="$libdir/pkgconfig" pkg-config --libs pathlab-planners)
# -std=c++20 after the flags: OMPL 1.5.2's ompl.pc, which pathlab-planners.pc requires, adds -std=c++14.
# shellcheck disable=SC2086
g++ $cflags -std=c++20 -O1 "$src/examples/plan2d/plan2d.cpp" -o "$work/plan2d-pc" $libs
LD_LIBRARY_PATH="$libdir" "$work/plan2d-pc"

echo "== dlopen_planners by soname"
cmake -S "$src/examples/dlopen_planners" -B "$work/dlopen" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DDLOPEN_PLANNERS_LOADER_DIRS="$libdir" "${hide[@]}" >/dev/null
cmake --build "$work/dlopen" >/dev/null
# The strings are read whole first: `strings | grep -q` under pipefail fails whenever grep's early exit kills
# strings with SIGPIPE.
names=$(strings "$work/dlopen/dlopen_planners")
if grep -qF "$prefix" <<<"$names"; then
  echo "dlopen_planners has the library's path built in, not its soname"; exit 1
fi
grep -qx "libpathlab_planners.so.0" <<<"$names" ||
  { echo "dlopen_planners does not name libpathlab_planners.so.0"; exit 1; }
# LD_LIBRARY_PATH stands in for the ld.so.conf entry a standard prefix has.
LD_LIBRARY_PATH="$libdir" "$work/dlopen/dlopen_planners"
echo "planners-only package: all passed"
