#!/usr/bin/env bash
# Brings up a single-node Slurm on this machine (munge, slurmctld and slurmd on localhost, from
# Debian 12's slurm-wlm; started by hand, no systemd), runs the smoke grid as a Slurm job array
# emitted by `starling sweep --emit-slurm`, and checks the records; then submits it again, cancels
# it mid-way and resubmits, as after a preemption, and checks that it finishes with every run once.
#   tools/slurm_test.sh [path/to/starling]
# Exit 0: passed; 1: failed; 77: Slurm cannot be brought up here (says why; ctest reports a skip).
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
starling=${1:-$root/build/src/starling}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}

skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

[ "$(id -u)" = 0 ] || skip "single-node Slurm needs root (slurmd runs jobs as their users); run as root"
for b in munged slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$b" >/dev/null || skip "$b not found; install Debian's slurm-wlm and munge (tools/install_deps.sh does)"
done
[ -x "$starling" ] || fail "no starling binary at $starling; build first"

t=$(mktemp -d /tmp/starling-slurm-XXXXXX)
host=$(hostname -s)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  rm -rf "$t"
}
trap cleanup EXIT

# munge: a key and a socket of our own, so that a system munged (if any) is left alone.
mkdir -p "$t/munge" "$t/state" "$t/spool"
chmod 700 "$t/munge"
dd if=/dev/urandom of="$t/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$t/munge/munge.key"
munged --force --key-file="$t/munge/munge.key" --socket="$t/munge/munge.socket" \
  --pid-file="$t/munge/munged.pid" --log-file="$t/munge/munged.log" --seed-file="$t/munge/munge.seed" \
  || skip "munged does not start: $(tail -n 3 "$t/munge/munged.log" 2>/dev/null)"
pids+=("$(cat "$t/munge/munged.pid" 2>/dev/null)")

# Ports of our own too.
cat > "$t/slurm.conf" <<CONF
ClusterName=starlingtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$t/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/slurmctld.log
SlurmdLogFile=$t/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
KillWait=30
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$t/slurm.conf

slurmctld -D -f "$SLURM_CONF" > "$t/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" > "$t/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 1 60); do
  state=$(sinfo -h -N -o '%T' 2>/dev/null | head -n 1)
  [ "$state" = idle ] && break
  sleep 1
done
if [ "$state" != idle ]; then
  echo "slurmctld log:"; tail -n 5 "$t/slurmctld.log" "$t/slurmctld.out" 2>/dev/null
  echo "slurmd log:"; tail -n 5 "$t/slurmd.log" "$t/slurmd.out" 2>/dev/null
  skip "the single-node Slurm did not come up (node state '${state:-none}' after 60 s); logs above"
fi
echo "single-node Slurm up: $(sinfo -h -o '%P %a %D %T %C')"

grid=configs/smoke.ini
out=$t/sweep
db=$out/sweep.sqlite
status() { "$starling" sweep "$grid" --out "$out" --status; }
wait_job() {  # until job $1 has left the queue, at most $2 s
  for _ in $(seq 1 "$2"); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 1
  done
  return 1
}

# submit.sh: the array (a store per task under $out/tasks/) and, after it, the merge step into $db.
submit() {  # $1: the emitted folder; sets array and merge to the two job ids
  local line
  line=$("$1/submit.sh") || fail "submit.sh failed: $line"
  echo "$line"
  array=$(sed -n 's/^submitted job array \([0-9]*\) and merge job \([0-9]*\) .*/\1/p' <<< "$line")
  merge=$(sed -n 's/^submitted job array \([0-9]*\) and merge job \([0-9]*\) .*/\2/p' <<< "$line")
  [ -n "$array" ] && [ -n "$merge" ] || fail "submit.sh printed no job ids: $line"
}
"$starling" sweep "$grid" --out "$out" --emit-slurm "$t/slurm" --slurm-parallel 2 || fail "--emit-slurm failed"
start=$(date +%s)
submit "$t/slurm"
wait_job "$array" 600 || fail "job $array still queued after 600 s: $(squeue -j "$array")"
echo "job array $array finished in $(( $(date +%s) - start )) s"
wait_job "$merge" 120 || fail "merge job $merge still queued 120 s after the array: $(squeue -j "$merge")"
status | tee "$t/status1"
grep -q "states: done 8" "$t/status1" || fail "not every run is done after the array and the merge; slurm logs: $(tail -n 3 "$t"/slurm/logs/*.out)"
n=$(sqlite3 "$db" "SELECT COUNT(*) FROM runs WHERE status = 'completed'")
[ "$n" = 16 ] || fail "expected 16 completed runs (8 train + 8 eval) in the merged store, found $n"
stores=$(ls "$out"/tasks/*/sweep.sqlite | wc -l)
[ "$stores" = 8 ] || fail "expected 8 per-task stores under $out/tasks, found $stores"
logs=$(ls "$t"/slurm/logs/*_*.out | grep -vc merge_ || true)
[ "$logs" = 8 ] || fail "expected 8 per-task Slurm logs, found $logs"
echo "records: $n completed runs merged from $stores task stores, 8 array task logs"

# Preemption: a longer grid, cancelled once some runs have started, then resubmitted.
# The copy lives in $t: its scenario, relative to the grid file's folder, becomes the repository's, absolute.
sed -e 's/^name = smoke/name = smoke-long/' -e 's/^env-steps = 64/env-steps = 640/' \
    -e "s#^scenario = \.\./sumo_scenarios/#scenario = $root/sumo_scenarios/#" "$grid" > "$t/long.ini"
grep -q "^scenario = $root/sumo_scenarios/" "$t/long.ini" || fail "could not point $t/long.ini at $root/sumo_scenarios"
grid=$t/long.ini
out=$t/long
db=$out/sweep.sqlite
"$starling" sweep "$grid" --out "$out" --emit-slurm "$t/slurm-long" --slurm-parallel 2 || fail "--emit-slurm failed"
submit "$t/slurm-long"
# Cancel while a train run is mid-way: it has recorded iterations and is still running (waiting for
# "two runs have iterations" could find both already trained on a fast or a busy machine).
running() {  # train runs with iterations still running, over every task store
  local n=0 f k
  for f in "$out"/tasks/*/sweep.sqlite; do
    [ -f "$f" ] || continue
    k=$(sqlite3 "$f" "SELECT COUNT(*) FROM runs r WHERE r.command = 'train' AND r.status = 'running' AND EXISTS (SELECT 1 FROM iterations i WHERE i.run_id = r.run_id)" 2>/dev/null) || k=0
    n=$((n + ${k:-0}))
  done
  echo "$n"
}
for _ in $(seq 1 300); do
  [ "$(running)" -ge 1 ] && break
  sleep 0.2
done
scancel "$array"
wait_job "$array" 120 || fail "job $array did not leave the queue after scancel"
# afterany: the merge step runs after a cancelled array too.
wait_job "$merge" 120 || fail "merge job $merge still queued 120 s after the cancelled array"
status | tee "$t/status2"
stopped=$(sqlite3 "$db" "SELECT COUNT(*) FROM runs WHERE status IN ('interrupted', 'running')")
echo "after scancel and merge: $stopped runs stopped mid-way"
[ "$stopped" -ge 1 ] || fail "scancel stopped no run mid-way (or the merge step did not record it)"
submit "$t/slurm-long"
wait_job "$array" 900 || fail "resubmitted job $array still queued after 900 s"
wait_job "$merge" 120 || fail "merge job $merge still queued 120 s after the resubmitted array"
status | tee "$t/status3"
grep -q "states: done 8" "$t/status3" || fail "not every run is done after the resubmission"
dup=$(sqlite3 "$db" "SELECT COUNT(*) FROM (SELECT run_name FROM runs WHERE command = 'train' GROUP BY run_name HAVING COUNT(*) > 1)")
[ "$dup" = 0 ] || fail "$dup runs were trained twice instead of resumed"
resumed=$(sqlite3 "$db" "SELECT COUNT(*) FROM sweep_runs WHERE attempts > 2")
echo "resubmission: every run done once; $resumed runs took more than one train attempt (resumed)"
echo "PASS"
