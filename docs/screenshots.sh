#!/usr/bin/env bash
# Screenshots of pathlab-gui for docs/gui.md, on the laptop screens of issue 19: 1280x720, and 1366x768 with
# QT_SCALE_FACTOR=1.25. Each shot: a fresh Xvfb at that size, openbox as the window manager, pathlab-gui on the
# paper's Bézier case 1 in one state (a plan shown, a comparison shown, the goal selected), then
# `import -window root` into docs/images/.
#
#   docs/screenshots.sh [BUILD_DIR]     (default: build; needs Xvfb, openbox, xdotool, ImageMagick's import)
#
# The app runs with a throw-away settings folder (XDG_CONFIG_HOME), so the shots never depend on, or change, a
# user's saved layout. Plans and comparisons are started with the app's own keys (Ctrl+R, Ctrl+Shift+R).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build}"
gui="$build/bin/pathlab-gui"
scene="$here/../scenes/paper/bezier_case1.yaml"
out="$here/images"
for tool in Xvfb openbox xdotool import; do
  command -v "$tool" >/dev/null || { echo "screenshots.sh: $tool is missing (apt-get install xvfb openbox xdotool imagemagick)" >&2; exit 2; }
done
[[ -x "$gui" ]] || { echo "screenshots.sh: $gui is not built" >&2; exit 2; }
mkdir -p "$out"

# shot NAME WIDTHxHEIGHT SCALE STATE: STATE is plan, compare or goal.
shot() {
  local name="$1" size="$2" scale="$3" state="$4" display=":$((90 + RANDOM % 400))"
  local config; config="$(mktemp -d)"
  Xvfb "$display" -screen 0 "${size}x24" -nolisten tcp >/dev/null 2>&1 &
  local xvfb=$!
  sleep 1
  DISPLAY="$display" openbox >/dev/null 2>&1 &
  local wm=$!
  sleep 1
  local select=()
  [[ "$state" == goal ]] && select=(--select goal)
  DISPLAY="$display" XDG_CONFIG_HOME="$config" XDG_DATA_HOME="$config" QT_SCALE_FACTOR="$scale" \
    QT_QPA_PLATFORM=xcb "$gui" "${select[@]}" "$scene" >/dev/null 2>&1 &
  local app=$!
  sleep 6
  case "$state" in
    plan) DISPLAY="$display" xdotool search --sync --onlyvisible --name "PathLab" windowactivate --sync key ctrl+r
          sleep 8 ;;
    compare) DISPLAY="$display" xdotool search --sync --onlyvisible --name "PathLab" windowactivate --sync key ctrl+shift+r
             sleep 25 ;;
  esac
  DISPLAY="$display" import -window root "$out/$name.png"
  echo "wrote $out/$name.png ($size, scale $scale, $state)"
  kill "$app" 2>/dev/null || true
  wait "$app" 2>/dev/null || true
  kill "$wm" "$xvfb" 2>/dev/null || true
  wait "$wm" "$xvfb" 2>/dev/null || true
  rm -rf "$config"
}

shot gui-laptop-plan 1280x720 1 plan
shot gui-laptop-compare 1280x720 1 compare
shot gui-laptop-goal 1366x768 1.25 goal
shot gui-laptop-plan-125 1366x768 1.25 plan
