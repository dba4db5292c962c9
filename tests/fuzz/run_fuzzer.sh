#!/usr/bin/env bash
# Runs one libFuzzer harness for a bounded time: run_fuzzer.sh HARNESS SEEDS WORK MAX_LEN SECONDS DICT.
# PATHLAB_FUZZ_SECONDS in the environment overrides SECONDS (e.g. PATHLAB_FUZZ_SECONDS=600 ctest -L fuzz).
# New inputs go to WORK/corpus (kept between runs), a crashing input to WORK/crash-*; the exit status is
# libFuzzer's: non-zero on a crash, sanitizer report, leak, timeout (-timeout) or memory blow-up (-rss_limit_mb).
set -euo pipefail
harness=$1 seeds=$2 work=$3 max_len=$4 dict=$6
seconds=${PATHLAB_FUZZ_SECONDS:-$5}
mkdir -p "$work/corpus"
echo "fuzz: $(basename "$harness") for ${seconds}s; seeds $seeds, corpus $work/corpus"
exec "$harness" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
  -max_len="$max_len" -print_final_stats=1 -dict="$dict" -artifact_prefix="$work/" "$work/corpus" "$seeds"
