#!/usr/bin/env bash
# Installs the built tree to a temporary prefix, then configures, builds and runs examples/plan2d and
# examples/dlopen_planners against it, as a user outside PathLab would (issue 3).
# Usage: run_examples.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"; src="$2"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null

# What the package config promises must be where it says.
libdir=""
for d in lib lib64 lib/x86_64-linux-gnu; do
  [[ -f "$prefix/$d/cmake/pathlab/pathlabConfig.cmake" ]] && libdir="$prefix/$d"
done
[[ -n "$libdir" ]] || { echo "no pathlabConfig.cmake under $prefix"; exit 1; }
for f in AStar.h WorkspaceAStar.h Bezier.h BezierCurve.h ToolKinematics.h Plugin.h Export.h; do
  [[ -f "$prefix/include/pathlab/planners/$f" ]] || { echo "missing installed header pathlab/planners/$f"; exit 1; }
done
[[ -e "$libdir/libpathlab_planners.so" ]] || { echo "missing $libdir/libpathlab_planners.so"; exit 1; }

for example in plan2d dlopen_planners; do
  cmake -S "$src/examples/$example" -B "$work/$example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
  cmake --build "$work/$example" >/dev/null
done

# The dlopen example must really load the library at run time, not link it.
if readelf -d "$work/dlopen_planners/dlopen_planners" | grep -q 'NEEDED.*pathlab'; then
  echo "dlopen_planners links a PathLab library; it must only dlopen it"; exit 1
fi

echo "== plan2d"
"$work/plan2d/plan2d"
echo "== dlopen_planners (the package's library)"
"$work/dlopen_planners/dlopen_planners"
echo "== dlopen_planners $libdir/libpathlab_planners.so"
"$work/dlopen_planners/dlopen_planners" "$libdir/libpathlab_planners.so"
# A wrong path fails with dlopen's message, not a crash.
if "$work/dlopen_planners/dlopen_planners" "$work/no-such-lib.so" 2>"$work/err.txt"; then
  echo "dlopen_planners succeeded on a missing library"; exit 1
fi
grep -q "cannot open shared object file" "$work/err.txt" || { cat "$work/err.txt"; exit 1; }
echo "examples: all passed"
