#!/usr/bin/env bash
# Installs the build tree to a temporary prefix and checks the installed binaries' RUNPATHs.
# Usage: check_installed_runpath.sh BUILD_DIR CHECKER
set -euo pipefail
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cmake --install "$1" --prefix "$work/prefix" >/dev/null
"$2" "$work/prefix"
