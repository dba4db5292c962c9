#!/usr/bin/env bash
# Slurm, proven (docs/cluster.md): starts a single-node Slurm on this machine (munged, slurmctld, slurmd, under a
# temporary configuration and spool folders of its own), submits scripts/slurm/compare-array.sbatch as an array of
# 4 shards and scripts/slurm/merge.sbatch with --dependency=afterok, and checks that the merged results.csv equals
# a single-machine `pathlab compare` cell for cell (seed, status, solved, path length, waypoints, collision checks;
# times differ). Stops every daemon it started, by process id.
#
# Usage: slurm_array_merge.sh SOURCE_DIR PATHLAB_BINARY
# Exit 0 passed, 1 failed, 77 skipped (CTest's SKIP_RETURN_CODE): not root, Slurm or MUNGE not installed, or a
# daemon refused to start. A skip always says why. PATHLAB_KEEP_SLURM_DIR=1 keeps the temporary folder.
set -uo pipefail

source_dir=${1:?usage: $0 SOURCE_DIR PATHLAB_BINARY}
pathlab=${2:?usage: $0 SOURCE_DIR PATHLAB_BINARY}
skip() {
  echo "SKIPPED: $*"
  exit 77
}
fail() {
  echo "FAILED: $*"
  exit 1
}

[ "$(id -u)" -eq 0 ] || skip "not root: slurmd must run as root to start jobs (CI runs this test as root)"
for tool in munged munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol python3; do
  command -v "$tool" >/dev/null || skip "$tool not found: install Debian's slurm-wlm and munge (scripts/lib.sh does)"
done
[ -x "$pathlab" ] || fail "$pathlab is not an executable"
pathlab=$(realpath "$pathlab")  # the jobs run in another folder
source_dir=$(realpath "$source_dir")

dir=$(mktemp -d /tmp/pathlab-slurm.XXXXXX) || fail "cannot create a temporary folder"
chmod 755 "$dir"  # munged wants its socket's folder searchable by all
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log" "$dir/out" "$dir/results"
pids=()

cleanup() {
  local pid
  for pid in "${pids[@]}"; do
    kill "$pid" 2>/dev/null
  done
  # Up to 10 s for a clean exit, then by force: every pid here is a daemon this script started.
  for _ in $(seq 50); do
    local alive=0
    for pid in "${pids[@]}"; do
      kill -0 "$pid" 2>/dev/null && alive=1
    done
    [ $alive -eq 0 ] && break
    sleep 0.2
  done
  for pid in "${pids[@]}"; do
    kill -9 "$pid" 2>/dev/null
  done
  if [ "${PATHLAB_KEEP_SLURM_DIR:-0}" = 1 ]; then
    echo "kept $dir"
  else
    rm -rf "$dir"
  fi
}
trap cleanup EXIT

show_logs() {
  local f
  for f in "$dir"/munge/munged.log "$dir"/log/*.log "$dir"/out/*; do
    [ -f "$f" ] || continue
    echo "---- $f (last 25 lines)"
    tail -n 25 "$f"
  done
}

# A pid from a daemon's pid file, waiting up to 10 s for it to appear.
read_pid() {
  local file=$1
  for _ in $(seq 50); do
    if [ -s "$file" ]; then
      cat "$file"
      return 0
    fi
    sleep 0.2
  done
  return 1
}

# A TCP port nothing on this machine listens on.
free_port() {
  local port
  for _ in $(seq 100); do
    port=$((20000 + RANDOM % 40000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      echo "$port"
      return 0
    fi
  done
  return 1
}

# ---- MUNGE, with a key and socket of its own.
head -c 1024 /dev/urandom >"$dir/munge/munge.key"
chmod 600 "$dir/munge/munge.key"
socket="$dir/munge/munge.socket"
munged --force --key-file="$dir/munge/munge.key" --socket="$socket" --pid-file="$dir/munge/munged.pid" \
  --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" ||
  { show_logs; skip "munged refused to start"; }
pid=$(read_pid "$dir/munge/munged.pid") || { show_logs; skip "munged wrote no pid file"; }
pids+=("$pid")
munge -S "$socket" -n | unmunge -S "$socket" >/dev/null || { show_logs; skip "munged does not answer on $socket"; }

# ---- Slurm: one node, this machine's CPUs and memory as slurmd sees them, no cgroups.
node_line=$(slurmd -C | head -n 1)
[[ $node_line == NodeName=* ]] || skip "slurmd -C did not describe this machine: $node_line"
node=${node_line#NodeName=}
node=${node%% *}
ctld_port=$(free_port) || skip "no free TCP port for slurmctld"
slurmd_port=$(free_port) || skip "no free TCP port for slurmd"
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$((ctld_port + 1))
export SLURM_CONF="$dir/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=pathlabtest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
# A failed shard could cancel the merge (kill_invalid_depend); the test does not rely on it (it watches the shards).
# Schedule every second with the builtin scheduler (no 30 s backfill passes): the test waits on it.
SchedulerParameters=kill_invalid_depend,sched_interval=1
SchedulerType=sched/builtin
ReturnToService=2
SlurmdTimeout=60
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=pathlab Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -i || { show_logs; skip "slurmctld refused to start"; }
pid=$(read_pid "$dir/slurmctld.pid") || { show_logs; skip "slurmctld wrote no pid file"; }
pids+=("$pid")
slurmd || { show_logs; skip "slurmd refused to start"; }
pid=$(read_pid "$dir/slurmd.pid") || { show_logs; skip "slurmd wrote no pid file"; }
pids+=("$pid")
state=
for _ in $(seq 60); do
  state=$(sinfo -h -N -o %T 2>/dev/null | head -n 1)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || { show_logs; skip "the Slurm node did not become idle (state '$state')"; }
echo "[${SECONDS}s] single-node Slurm up: node $node, slurmctld port $ctld_port, slurmd port $slurmd_port"

# ---- The comparison: 2 scenes, 2 planners, 4 runs (16 cells, 4 per shard).
cfg="$dir/comparison.cfg"
cat >"$cfg" <<EOF
[benchmark]
time_limit = 1
runs = 4
seed = 7
scenes = $source_dir/scenes/paper/bezier_case1.yaml $source_dir/scenes/paper/astar_case1.yaml
[planner]
AStar = AStar
RRTConnect = RRTConnect
EOF
"$pathlab" compare --config "$cfg" --jobs 1 --no-pictures --out "$dir/single" >"$dir/out/single.txt" 2>&1 ||
  { show_logs; fail "the single-machine comparison failed"; }

export PATHLAB="$pathlab"
array=$(sbatch --parsable --array=1-4 --chdir="$dir" --output="$dir/out/compare-%A_%a.txt" \
  "$source_dir/scripts/slurm/compare-array.sbatch" "$cfg" "$dir/results") || { show_logs; fail "sbatch of the array failed"; }
array=${array%%;*}
echo "[${SECONDS}s] submitted array job $array (4 shards)"
merge=$(sbatch --parsable --dependency="afterok:$array" --chdir="$dir" --output="$dir/out/merge-%j.txt" \
  "$source_dir/scripts/slurm/merge.sbatch" "$dir/results" --no-pictures) || { show_logs; fail "sbatch of the merge failed"; }
merge=${merge%%;*}
echo "[${SECONDS}s] submitted merge job $merge (afterok:$array)"
# Polled every 0.5 s rather than sbatch --wait, whose back-off polling added up to 15 s here. A shard that ends
# in any state but COMPLETED fails the test at once (its merge would wait for ever, or until kill_invalid_depend
# cancels it).
merge_state=
for _ in $(seq 240); do
  failed_shards=$(scontrol -o show job "$array" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 |
    grep -v -x -E 'PENDING|CONFIGURING|RUNNING|COMPLETING|COMPLETED' | sort | uniq -c | tr -s ' \n' ' ')
  [ -z "$failed_shards" ] || { show_logs; fail "shards of array job $array ended as:$failed_shards"; }
  merge_state=$(scontrol -o show job "$merge" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2)
  case $merge_state in
  PENDING | CONFIGURING | RUNNING | COMPLETING | "") sleep 0.5 ;;
  *) break ;;
  esac
done
echo "[${SECONDS}s] merge job $merge ended: ${merge_state:-unknown}"
[ "$merge_state" = COMPLETED ] || { show_logs; fail "the merge job did not complete (state '${merge_state:-unknown}')"; }
for k in 1 2 3 4; do
  [ -f "$dir/results/shard-$k/results.csv" ] || { show_logs; fail "shard $k wrote no results.csv"; }
done

# ---- Cell for cell.
python3 - "$dir/single/results.csv" "$dir/results/all/results.csv" <<'EOF' || { show_logs; exit 1; }
import csv, sys
columns = ["seed", "status", "solved", "joint_path_length_rad", "waypoints", "collision_checks"]
def rows(path):
    with open(path, newline="") as f:
        return {(r["scene"], r["planner"], r["run"]): r for r in csv.DictReader(f)}
single, merged = rows(sys.argv[1]), rows(sys.argv[2])
problems = []
if len(single) != 16:
    problems.append(f"the single-machine run has {len(single)} rows, expected 16")
if set(single) != set(merged):
    problems.append(f"cells only in the single run: {sorted(set(single) - set(merged))}; "
                    f"only in the merge: {sorted(set(merged) - set(single))}")
for key in sorted(set(single) & set(merged)):
    for c in columns:
        if single[key][c] != merged[key][c]:
            problems.append(f"{key} {c}: single {single[key][c]!r}, merged {merged[key][c]!r}")
if problems:
    print("FAILED: the merged results.csv differs from the single-machine run:")
    print("\n".join(problems))
    sys.exit(1)
print(f"merged results.csv equals the single-machine run in {len(single)} cells x {len(columns)} columns")
EOF
for f in bezier_case1.log astar_case1.log summary.md; do
  [ -s "$dir/results/all/$f" ] || fail "the merge wrote no $f"
done
echo "[${SECONDS}s] PASSED"
