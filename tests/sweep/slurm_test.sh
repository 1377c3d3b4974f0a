#!/usr/bin/env bash
# A real Slurm cluster on localhost runs a sweep's generated job array (docs/sweep.md):
# munged, slurmctld and slurmd with a generated slurm.conf in a temporary directory (one node,
# 2 CPUs, ports of our own, proctrack/linuxproc, task/none), then submit.sh (the array and the
# merge job that waits for it), and the merged table must equal the single-machine one.
# The daemons are stopped by their pids on exit. Needs root and the Debian packages slurmctld,
# slurmd and munge (scripts/install-deps.sh). Usage: slurm_test.sh HIC_SIM SOURCE_DIR
set -u
HIC_SIM=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
SRC=$2
PY=/usr/bin/python3
SKIP=77  # CTest SKIP_RETURN_CODE

if [ "$(id -u)" -ne 0 ]; then echo "SKIP: the Slurm test runs as root (SlurmdUser=root)"; exit $SKIP; fi
for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool not installed (bash scripts/install-deps.sh)"; exit 1; }
done

T=$(mktemp -d /tmp/hic-slurm.XXXXXX)
chmod 755 "$T"
pids=()
stop_daemons() {
  for ((k = ${#pids[@]} - 1; k >= 0; k--)); do kill "${pids[k]}" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$T"
}
trap stop_daemons EXIT
show_logs() {
  for f in "$T"/munged.log "$T"/slurmctld.log "$T"/slurmd.log "$T"/out/logs/*; do
    [ -f "$f" ] || continue
    echo "----- $f (last 40 lines)"
    tail -n 40 "$f"
  done
}
die() { echo "FAIL: $*"; show_logs; exit 1; }
# wait_for SECONDS WHAT COMMAND...: polls COMMAND every 0.5 s.
wait_for() {
  local seconds=$1 what=$2
  shift 2
  for _ in $(seq 1 $((seconds * 2))); do "$@" >/dev/null 2>&1 && return 0; sleep 0.5; done
  die "timed out after ${seconds}s waiting for $what"
}

# munge: a fresh key and a socket of our own.
dd if=/dev/urandom of="$T/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge.key"
munged -F -f --key-file="$T/munge.key" --socket="$T/munge.sock" --pid-file="$T/munged.pid" \
  --log-file="$T/munged.log" --seed-file="$T/munged.seed" >>"$T/munged.log" 2>&1 &
pids+=($!)
wait_for 15 "munged's socket" test -S "$T/munge.sock"

# Ports from the pid, away from the defaults (6817/6818), so parallel sessions rarely meet.
base=$((20000 + ($$ % 2000) * 2))
node=$(hostname -s)
mkdir -p "$T/state" "$T/spool"
cat >"$T/slurm.conf" <<CONF
ClusterName=hictest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge.sock
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
PlugStackConfig=$T/plugstack.conf
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
: >"$T/plugstack.conf"
export SLURM_CONF=$T/slurm.conf

slurmctld -D -c -f "$SLURM_CONF" >>"$T/slurmctld.log" 2>&1 &
pids+=($!)
wait_for 30 "slurmctld to answer" scontrol ping
slurmd -D -f "$SLURM_CONF" -N "$node" >>"$T/slurmd.log" 2>&1 &
pids+=($!)
node_idle() { sinfo -h -n "$node" -o %T | grep -q '^idle'; }
wait_for 60 "node $node to be idle" node_idle

# The sweep: 24 variants of Fig. 5 as 3 shards on the 2-CPU node, and on this machine.
SWEEP=$SRC/tests/sweep/fig5_small.json
"$HIC_SIM" sweep "$SWEEP" --slurm-script 3 -o "$T/out" --time 00:05:00 >"$T/gen.log" 2>&1 ||
  die "--slurm-script failed: $(cat "$T/gen.log")"
for f in sweep.sbatch merge.sbatch submit.sh; do [ -f "$T/out/$f" ] || die "no $f written"; done
grep -q '^#SBATCH --array=0-2$' "$T/out/sweep.sbatch" || die "sweep.sbatch has no --array=0-2: $(cat "$T/out/sweep.sbatch")"
bash "$T/out/submit.sh" >"$T/submit.log" 2>&1 || die "submit.sh failed: $(cat "$T/submit.log")"
echo "$(cat "$T/submit.log")"
queue_empty() { [ -z "$(squeue -h -o %i)" ]; }
wait_for 150 "the array and merge jobs to leave the queue" queue_empty
[ -f "$T/out/results.csv" ] || die "the merge job wrote no results.csv"
grep -q '"complete": true' "$T/out/results.meta.json" || die "merged table not complete: $(cat "$T/out/results.meta.json")"

"$HIC_SIM" sweep "$SWEEP" -o "$T/local" -j 2 >"$T/local.log" 2>&1 || die "local sweep failed: $(cat "$T/local.log")"
for ext in csv jsonl; do
  "$PY" "$SRC/tests/sweep/strip_wall_time.py" "$T/out/results.$ext" >"$T/cluster.$ext"
  "$PY" "$SRC/tests/sweep/strip_wall_time.py" "$T/local/results.$ext" >"$T/local.$ext"
  cmp -s "$T/cluster.$ext" "$T/local.$ext" ||
    die "cluster results.$ext differs from the single-machine one: $(diff "$T/cluster.$ext" "$T/local.$ext" | head -5)"
done
rows=$(($(wc -l <"$T/out/results.csv") - 1))
[ "$rows" -eq 24 ] || die "expected 24 rows, got $rows"
echo "Slurm test passed: 3 array tasks + merge job, $rows rows equal to the single-machine sweep"
