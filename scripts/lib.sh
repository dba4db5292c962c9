# Shared by scripts/demo and scripts/test: install missing Debian packages, configure, build.
# Sourced, not run. Honours BUILD_DIR (default build), PATHLAB_JOBS, PATHLAB_CMAKE_ARGS, and for the sanitizer
# trees (pathlab_sanitize) ASAN_BUILD_DIR (default build-asan) and TSAN_BUILD_DIR (default build-tsan).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"

# Debian bookworm packages PathLab builds, tests and runs with.
PATHLAB_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libompl-dev ompl-demos
  libfcl-dev libeigen3-dev liburdfdom-dev liburdfdom-headers-dev libyaml-cpp-dev libcli11-dev
  libassimp-dev libqhull-dev libtinyxml2-dev
  libgtest-dev libgmock-dev libbenchmark-dev libpng-dev libboost-dev
  libosmesa6-dev python3-glad
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev
  xvfb xauth sqlite3
  slurm-wlm munge
  clang clang-tidy clang-format-14 libclang-rt-14-dev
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

# The sanitizer, fuzz and clang-tidy trees (docs/sanitizers.md), run by `PATHLAB_SANITIZE=1 scripts/test`:
#   ASAN_BUILD_DIR  clang, -fsanitize=address,undefined, libFuzzer harnesses: every test but the `package`
#                   ones (they build a consumer against the install with the plain compiler), the `fuzz`
#                   tests (PATHLAB_FUZZ_SECONDS each) and clang-tidy (`tidy`).
#   TSAN_BUILD_DIR  clang, -fsanitize=thread: only the programs with multi-threaded tests, `ctest -L concurrency`.
# Both are -O1 -g: fast enough to run the suite, exact enough to read the reports. Prints each tree's ctest
# summary and returns non-zero when any tree fails.
pathlab_sanitize() {
  local jobs="${PATHLAB_JOBS:-$(nproc)}"
  local asan="${ASAN_BUILD_DIR:-$ROOT/build-asan}" tsan="${TSAN_BUILD_DIR:-$ROOT/build-tsan}"
  local common=(-G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_C_FLAGS_RELEASE=-O1 -DNDEBUG" "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG"
    -DPATHLAB_BUILD_BENCH=OFF -DPATHLAB_BUILD_GUI=OFF -DPATHLAB_WERROR=ON)
  local supp="$ROOT/tests/sanitizers"
  # Too slow under ASan for CI (60-120 s of exact A* over ten 5-joint chains, against a time limit): it runs
  # in the normal tree; by hand in this one with `ctest -R FiveJointChains`.
  local slow='^AStar\.FiveJointChainsPassTheRecheck$'
  # The cancel-latency program runs every OMPL planner, some of which leak states inside OMPL 1.5.2 (SST,
  # LazyPRM, FMT*: see bench/soak.cpp), and measures time, which sanitizers distort; it runs in the normal tree.
  slow+='|^PaperScenes/CancelLatency\.'
  # clang-tidy takes about 6 minutes on 2 cores: run by PATHLAB_TIDY=1, not on every CI run.
  # The soak measures RSS growth, which ASan's allocator changes; it runs in the normal tree. The cluster test
  # proves the Slurm scripts (daemons, array, merge), not memory safety, which the compare tests cover here.
  local labels='package|soak|cluster'
  if [ "${PATHLAB_TIDY:-0}" != "1" ]; then labels+='|tidy'; fi
  local failed=()

  echo "pathlab: ASan+UBSan tree $asan"
  if cmake -S "$ROOT" -B "$asan" "${common[@]}" -DPATHLAB_SANITIZE=address,undefined -DPATHLAB_FUZZ=ON &&
    cmake --build "$asan" -j "$jobs"; then
    (cd "$asan" &&
      ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1" \
      LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0" \
      UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
      ctest --output-on-failure -j "$jobs" -LE "$labels" -E "$slow") || failed+=("asan+ubsan/fuzz/tidy")
  else
    failed+=("asan+ubsan build")
  fi

  echo "pathlab: TSan tree $tsan"
  if cmake -S "$ROOT" -B "$tsan" "${common[@]}" -DPATHLAB_SANITIZE=thread &&
    cmake --build "$tsan" -j "$jobs" --target pathlab_concurrency_tests; then
    (cd "$tsan" &&
      TSAN_OPTIONS="suppressions=$supp/tsan.supp:halt_on_error=1:second_deadlock_stack=1" \
      ctest --output-on-failure -j "$jobs" -L concurrency) || failed+=("tsan")
  else
    failed+=("tsan build")
  fi

  if ((${#failed[@]} > 0)); then
    echo "pathlab: sanitizer trees FAILED: ${failed[*]}"
    return 1
  fi
  echo "pathlab: sanitizer trees passed (asan+ubsan with fuzz$( [ "${PATHLAB_TIDY:-0}" = "1" ] && echo " and tidy" ), tsan)"
}
