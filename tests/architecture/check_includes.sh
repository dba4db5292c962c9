#!/usr/bin/env bash
# Module boundaries (STYLE.md §1): each folder may not include what it must not link.
# Usage: check_includes.sh SOURCE_ROOT   (exit 1 and list every offending line; exit 2 when SOURCE_ROOT lacks a
# folder a rule names, so a wrong root or a moved folder fails instead of passing on nothing)
set -u
root="${1:-}"
[ -n "$root" ] && [ -d "$root" ] || { echo "architecture: '$root' is not a folder"; exit 2; }
status=0
# rule: folder @ forbidden include pattern (extended regex on #include lines) @ why
rules=(
  "core@#include *[<\"](Q[A-Za-z]*|QtCore|QtGui|QtWidgets|GL/|glad/|pathlab/render|pathlab/gui)@core knows no Qt and no GL"
  "plugins@#include *[<\"](pathlab/core|fcl/|urdf|yaml-cpp|Q[A-Za-z]*|GL/|glad/)@planners know only OMPL and Eigen"
  "app/render@#include *[<\"](Q[A-Za-z]*|ompl/|fcl/|urdf|pathlab/core|GL/osmesa)@the renderer knows GL only"
  "app/offscreen@#include *[<\"](Q[A-Za-z]*|pathlab/core|pathlab/render|glad/)@the offscreen context knows OSMesa only"
  "app/cli@#include *[<\"](Q[A-Za-z]*|pathlab/charts/Charts|pathlab/charts/Export)@pathlab must not link Qt (libOpenGL beside OSMesa); plots live in pathlab-plot"
  "examples@#include *[<\"](pathlab/core)@the examples use only the planners, as any OMPL program would"
  "app@#include *[<\"](fcl/|urdf_parser)@the app is thin: it goes through core"
  "app/gui@#include *[<\"](GL/osmesa|pathlab/offscreen|GL/gl\\.h)@the GUI draws through Qt's GL context (OSMesa must not share its process)"
)
for rule in "${rules[@]}"; do
  IFS='@' read -r folder pattern why <<<"$rule"
  if [ ! -d "$root/$folder" ]; then
    echo "architecture: $root has no folder $folder/ (wrong root, or a rule that names a moved folder)"
    exit 2
  fi
  hits=$(grep -rnE "$pattern" "$root/$folder" --include='*.h' --include='*.hpp' --include='*.cpp' --include='*.cc' || true)
  if [ -n "$hits" ]; then
    echo "architecture: $folder/ includes what it must not ($why):"
    echo "$hits"
    status=1
  fi
done
[ $status -eq 0 ] && echo "architecture: include rules hold"
exit $status
