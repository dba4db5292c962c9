#!/usr/bin/env bash
# Instructions spent in a planner's solve() on a scene, counted by callgrind (repeatable on a noisy machine,
# unlike times). Usage: bench/callgrind_solve.sh PATHLAB_BINARY PLANNER SCENE [pathlab plan options...]
# Prints "PLANNER SCENE INSTRUCTIONS". The count covers everything solve() calls (collision checks included).
# PATHLAB_SOLVE_CLASS names the class whose solve() is counted when it is not the planner's name (a binary
# from before BezierPaper had a class of its own ran it as Bezier::solve: PATHLAB_SOLVE_CLASS=Bezier).
set -euo pipefail
bin="$1" planner="$2" scene="$3"
shift 3
command -v valgrind >/dev/null || { echo "callgrind_solve: valgrind is not installed" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# The planner classes live in pathlab::planners; OMPL's own are ompl::geometric::NAME::solve. AStar and
# WorkspaceAStar inherit solve() from pathlab::planners::BestFirstPlanner (only the planner run calls it). The
# pattern is the whole signature: a lambda inside solve() is named "...::NAME::solve(...)::{lambda()#1}", and a
# pattern that matched it too would toggle collection off while the lambda runs. PATHLAB_SOLVE_CLASS names the
# class when it differs from the planner's name.
class="${PATHLAB_SOLVE_CLASS:-$planner}"
signature="solve(ompl::base::PlannerTerminationCondition const&)"
valgrind --tool=callgrind --callgrind-out-file="$out/cg" --collect-atstart=no \
  "--toggle-collect=*::${class}::${signature}" "--toggle-collect=*::BestFirstPlanner::${signature}" \
  "$bin" plan "$scene" --planner "$planner" --seed 1 --time 300 "$@" >"$out/log" 2>&1 || status=$?
# Exit 1 is a plan that ran and found no path (BezierPaper on a scene whose curve collides): its solve() counts.
if [ "${status:-0}" -ne 0 ] && [ "${status:-0}" -ne 1 ]; then
  cat "$out/log" >&2
  exit 1
fi
# A solve cut short by the time limit (valgrind runs 50x slower, more on a loaded machine) counts less work:
# refuse it rather than print a count that looks like a speed-up.
if grep -q ": Timeout" "$out/log"; then
  echo "callgrind_solve: $planner on $scene hit the time limit under valgrind; the count would be partial" >&2
  exit 1
fi
ir=$(grep -E '^(summary|totals):' "$out/cg" | head -1 | awk '{print $2}')
echo "$planner $(basename "$scene" .yaml) $ir"
