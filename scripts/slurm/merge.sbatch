#!/bin/bash
# Joins the shards that scripts/slurm/compare-array.sbatch wrote, once every array task has succeeded
# (docs/cluster.md):
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/merge.sbatch RESULTS [OPTIONS...]
#
# writes RESULTS/all: one OMPL log per scene, results.csv, summary.md, plots/, pictures/, as a single-machine
# `pathlab compare` would. OPTIONS go to `pathlab merge` as they are. PATHLAB names the pathlab binary (default:
# pathlab on PATH).
#SBATCH --job-name=pathlab-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=pathlab-merge-%j.out
set -euo pipefail

if [ $# -lt 1 ]; then
  echo "usage: sbatch --dependency=afterok:ARRAY_JOB_ID $0 RESULTS_DIR [pathlab merge options...]" >&2
  exit 2
fi
results=$1
shift
shopt -s nullglob
shards=("$results"/shard-*)
if [ ${#shards[@]} -eq 0 ]; then
  echo "pathlab: no shard-* folders in $results" >&2
  exit 1
fi
echo "pathlab: merging ${#shards[@]} shards of $results on $(hostname) into $results/all"
exec "${PATHLAB:-pathlab}" merge "${shards[@]}" --out "$results/all" "$@"
