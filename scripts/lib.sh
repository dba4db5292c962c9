# Shared by scripts/demo and scripts/test: install missing Debian packages, configure, build.
# Sourced, not run. Honours BUILD_DIR (default build), PATHLAB_JOBS, PATHLAB_CMAKE_ARGS.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"

# Debian bookworm packages PathLab builds, tests and runs with.
PATHLAB_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libompl-dev ompl-demos libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libboost-program-options-dev
  libfcl-dev libeigen3-dev liburdfdom-dev liburdfdom-headers-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev libpng-dev
  libosmesa6-dev python3-glad
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev
  xvfb xauth sqlite3
)

pathlab_install_packages() {
  local missing=()
  local p
  for p in "${PATHLAB_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if ((${#missing[@]} == 0)); then
    echo "pathlab: all ${#PATHLAB_PACKAGES[@]} Debian packages are installed"
    return
  fi
  echo "pathlab: installing missing Debian packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

pathlab_build() {
  local jobs="${PATHLAB_JOBS:-$(nproc)}"
  local extra=()
  if [ "${CI:-}" = "true" ]; then extra+=(-DPATHLAB_WERROR=ON); fi
  # shellcheck disable=SC2206
  extra+=(${PATHLAB_CMAKE_ARGS:-})
  cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "${extra[@]}"
  cmake --build "$BUILD_DIR" -j "$jobs"
}
