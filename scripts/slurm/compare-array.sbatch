#!/bin/bash
# One shard of a PathLab comparison per Slurm array task (docs/cluster.md):
#
#   array=$(sbatch --parsable --array=1-4 scripts/slurm/compare-array.sbatch COMPARISON.cfg RESULTS [OPTIONS...])
#   sbatch --dependency=afterok:${array%%;*} scripts/slurm/merge.sbatch RESULTS
#
# Task K of an array 1-N runs `pathlab compare --config COMPARISON.cfg --shard K/N` into RESULTS/shard-K, with
# --jobs set to the task's CPUs; OPTIONS go to `pathlab compare` as they are. Pictures are left to the merge.
# --resume lets a requeued task (after a node failure) keep the runs it had finished. PATHLAB names the pathlab
# binary (default: pathlab on PATH). The #SBATCH lines are defaults; sbatch's own options override them.
#SBATCH --job-name=pathlab-compare
#SBATCH --array=1-4
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=pathlab-compare-%A_%a.out
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=1-N $0 COMPARISON.cfg RESULTS_DIR [pathlab compare options...]" >&2
  exit 2
fi
config=$1
results=$2
shift 2
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "pathlab: not a Slurm array task; submit with sbatch --array=1-N" >&2
  exit 2
fi
n=$SLURM_ARRAY_TASK_COUNT
k=$SLURM_ARRAY_TASK_ID
# Shard K of N needs task ids 1..N, one task each (a throttle such as 1-16%4 is fine).
if [ "$SLURM_ARRAY_TASK_MIN" != 1 ] || [ "$SLURM_ARRAY_TASK_MAX" != "$n" ]; then
  echo "pathlab: the array must be 1-N, one task per shard; got ids $SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX for $n tasks" >&2
  exit 2
fi
mkdir -p "$results"
echo "pathlab: shard $k/$n of $config on $(hostname) into $results/shard-$k"
exec "${PATHLAB:-pathlab}" compare --config "$config" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --no-pictures --resume --out "$results/shard-$k" "$@"
