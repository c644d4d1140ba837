#!/usr/bin/env bash
# A real SLURM test on one node: installs Debian's slurm-wlm and munge (apt,
# needs root), starts munged, slurmctld and slurmd on localhost, submits a
# job array of sweep shards with sbatch (tools/cluster/slurm_sweep.sh),
# merges them and checks that the merged table equals the unsharded one
# (outside the wall-clock columns). Stops the daemons it started.
#
#   tools/cluster/slurm_test.sh [WORKDIR]        (default: a temporary dir)
#
# ECODRIVE=path/to/ecodrive selects the binary (default: target/release/
# ecodrive, built if missing). Exit 0 on success.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
WORK=${1:-$(mktemp -d /tmp/ecodrive-slurm.XXXXXX)}
mkdir -p "$WORK"
ECODRIVE=${ECODRIVE:-$ROOT/target/release/ecodrive}
[ -x "$ECODRIVE" ] || (cd "$ROOT" && cargo build --release --locked)
export ECODRIVE
t0=$(date +%s)

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  echo "== installing slurm-wlm and munge (apt)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi

HOST=$(hostname -s)
CPUS=$(nproc)
MEM=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
CONF=$WORK/etc
mkdir -p "$CONF" "$WORK/spool/ctld" "$WORK/spool/d" "$WORK/log" "$WORK/munge"
cat > "$CONF/slurm.conf" <<CONFEOF
ClusterName=ecodrive-test
SlurmctldHost=$HOST
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$WORK/munge/munge.socket.2
StateSaveLocation=$WORK/spool/ctld
SlurmdSpoolDir=$WORK/spool/d
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/log/slurmctld.log
SlurmdLogFile=$WORK/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
NodeName=$HOST CPUs=$CPUS RealMemory=$MEM State=UNKNOWN
PartitionName=test Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONFEOF
export SLURM_CONF=$CONF/slurm.conf

PIDS=()
cleanup() {
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
}
trap cleanup EXIT

echo "== starting munged, slurmctld, slurmd on $HOST ($CPUS CPUs)"
dd if=/dev/urandom of="$WORK/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$WORK/munge/munge.key"
munged --force --foreground --key-file="$WORK/munge/munge.key" \
  --socket="$WORK/munge/munge.socket.2" --pid-file="$WORK/munge/munged.pid" \
  --log-file="$WORK/log/munged.log" --seed-file="$WORK/munge/seed" \
  >"$WORK/log/munged.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$WORK/munge/munge.socket.2" ] && break; sleep 0.1; done
slurmctld -D -i -f "$SLURM_CONF" >"$WORK/log/slurmctld.out" 2>&1 &
PIDS+=($!)
sleep 1
slurmd -D -f "$SLURM_CONF" >"$WORK/log/slurmd.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 100); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 0.3
done
sinfo

echo "== sweep as a job array of 3 shards"
cat > "$WORK/grid.toml" <<GRIDEOF
scenarios = ["analog-11084"]
seeds = 3
master_seed = 15
[[noise]]
sigma_mps2 = 0.0
mu_mps2 = 0.0
phase_s = 0.0
[[noise]]
sigma_mps2 = 0.5
mu_mps2 = 0.0
phase_s = 0.0
GRIDEOF
cd "$WORK"
sbatch --wait --array=1-3 --cpus-per-task=1 --mem-per-cpu=300M --time=00:10:00 \
  --output="$WORK/log/shard-%a.log" \
  "$ROOT/tools/cluster/slurm_sweep.sh" "$WORK/grid.toml" "$WORK/out"
ls "$WORK/out"
"$ECODRIVE" sweep merge "$WORK"/out/shard-*-of-3 --out "$WORK/merged" >/dev/null
echo "== unsharded reference"
"$ECODRIVE" sweep --grid "$WORK/grid.toml" --threads "$CPUS" --quiet --out "$WORK/whole" >/dev/null
python3 - "$WORK/merged/sweep.csv" "$WORK/whole/sweep.csv" <<'PYEOF'
import csv, sys
timing = {"solve_time_mean_s", "solve_time_median_s", "solve_time_p95_s", "solve_time_max_s", "wall_s"}
def table(p):
    with open(p, newline="") as f:
        rows = list(csv.reader(f))
    keep = [i for i, c in enumerate(rows[0]) if c not in timing]
    return [[r[i] for i in keep] for r in rows]
a, b = table(sys.argv[1]), table(sys.argv[2])
assert len(a) == len(b) == 5, (len(a), len(b))
assert a == b, "merged table differs from the unsharded one"
print(f"merged SLURM shards == unsharded table ({len(a) - 1} runs, {len(a[0])} columns)")
PYEOF
echo "== SLURM test passed in $(( $(date +%s) - t0 )) s"
