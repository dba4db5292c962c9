#!/usr/bin/env bash
# The include checker must catch each of its rules and refuse a wrong root, or architecture.include_rules could
# pass on nothing. Usage: check_includes_selftest.sh CHECKER FIXTURE_ROOT
set -u
checker="$1" fixture="$2"
fail=0
out=$("$checker" "$fixture"); rc=$?
[ "$rc" -eq 1 ] || { echo "selftest: expected exit 1 on the fixture, got $rc"; fail=1; }
# Each rule's folder, the fixture file that breaks it.
for folder in core plugins app/render app/offscreen app/cli examples app app/gui; do
  grep -q "^architecture: $folder/ includes what it must not" <<<"$out" ||
    { echo "selftest: the rule for $folder/ did not fire"; fail=1; }
done
for f in core/Bad.cpp plugins/Bad.cpp app/render/Bad.cpp app/offscreen/Bad.cpp app/cli/Bad.cpp examples/Bad.cpp \
  app/view/Bad.cpp app/gui/Bad.cpp; do
  grep -q "$fixture/$f:" <<<"$out" || { echo "selftest: $f was not reported"; fail=1; }
done
empty=$(mktemp -d); trap 'rm -rf "$empty"' EXIT
"$checker" "$empty" >/dev/null; rc=$?
[ "$rc" -eq 2 ] || { echo "selftest: expected exit 2 on a root without the folders, got $rc"; fail=1; }
"$checker" "$empty/none" >/dev/null; rc=$?
[ "$rc" -eq 2 ] || { echo "selftest: expected exit 2 on a missing root, got $rc"; fail=1; }
[ "$fail" -eq 0 ] && echo "selftest: every include rule fires on its fixture; wrong roots are refused"
exit "$fail"
