#!/usr/bin/env bash
# Instructions one pass over a grid map's queries costs (bench_grid --once), counted by callgrind: repeatable on a
# shared machine, unlike times. Usage: bench/callgrind_grid.sh BENCH_GRID_BINARY [MAP...]
# Prints "MAP SOLVER INSTRUCTIONS" for the reference A*, AStar with lazy edges and AStar with eager edges, and the
# ratio of each AStar count to the reference's. Default maps: every map bench_grid knows.
set -euo pipefail
bin="$1"
shift
maps=("$@")
[ ${#maps[@]} -gt 0 ] || maps=(maze512-1 maze512-4 random512-25 arena)
command -v valgrind >/dev/null || { echo "callgrind_grid: valgrind is not installed" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for map in "${maps[@]}"; do
  declare -A count=()
  for solver in reference astar astar-eager; do
    valgrind --tool=callgrind --callgrind-out-file="$out/cg" --collect-atstart=no \
      "--toggle-collect=*countedPass*" "$bin" --once "$solver" "$map" >"$out/log" 2>&1 ||
      { cat "$out/log" >&2; exit 1; }
    count[$solver]=$(grep -E '^(summary|totals):' "$out/cg" | head -1 | awk '{print $2}')
    echo "$map $solver ${count[$solver]}"
  done
  awk -v m="$map" -v r="${count[reference]}" -v l="${count[astar]}" -v e="${count[astar-eager]}" \
    'BEGIN { printf "%s ratio astar %.2f astar-eager %.2f\n", m, l / r, e / r }'
done
