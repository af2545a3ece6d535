#!/usr/bin/env bash
# ctest label `slurm`: a single-node Slurm cluster on this machine, without systemd (munged as the
# munge user; slurmctld and slurmd as root from a generated slurm.conf in a scratch folder), runs
# a 4-shard fixed-clock sweep submitted with `strm slurm --submit`; the merged run folder's rows
# must equal the same sweep run here in one process, except the wall-time columns. Stops the
# daemons it started, by pid. Where it cannot start a daemon it fails with the reason.
# usage: run_slurm_test.sh STRM_BINARY
set -euo pipefail
STRM=$(readlink -f "$1")
fail() { echo "slurm test: FAIL: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "must run as root (munged runs as the munge user, slurmd as root)"
for b in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$b" >/dev/null || fail "$b not found (apt-get install -y slurm-wlm munge)"
done
id munge >/dev/null 2>&1 || fail "no munge user (apt-get install -y munge)"
[ -x "$STRM" ] || fail "strm binary '$1' not found"

S=$(mktemp -d /tmp/strm-slurm.XXXXXX)
chmod 755 "$S"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.2; done
    kill -9 "$p" 2>/dev/null || true
  done
  [ "${STRM_KEEP_SLURM_SCRATCH:-0}" = 1 ] || rm -rf "$S"
}
trap cleanup EXIT
logtail() { echo "--- $1"; tail -n 15 "$1" 2>/dev/null || true; }

# munge: a scratch socket, and this machine's key or a generated one.
M=$S/munge
mkdir -p "$M"
if [ -r /etc/munge/munge.key ]; then cp /etc/munge/munge.key "$M/munge.key"
else dd if=/dev/urandom of="$M/munge.key" bs=1024 count=1 status=none; fi
chown -R munge:munge "$M"
chmod 711 "$M"  # the socket must be reachable by every user
chmod 400 "$M/munge.key"
setpriv --reuid=munge --regid=munge --init-groups munged -F --socket="$M/munge.socket" \
  --key-file="$M/munge.key" --pid-file="$M/munged.pid" --log-file="$M/munged.log" \
  --seed-file="$M/munged.seed" 2>"$M/munged.err" &
pids+=($!)
for _ in $(seq 50); do [ -S "$M/munge.socket" ] && break; kill -0 "${pids[0]}" 2>/dev/null || break; sleep 0.2; done
[ -S "$M/munge.socket" ] || { logtail "$M/munged.log"; logtail "$M/munged.err"; fail "munged did not start (log above)"; }
munge -S "$M/munge.socket" -n | unmunge -S "$M/munge.socket" >/dev/null ||
  fail "munge does not round-trip a credential through $M/munge.socket"

# Slurm: one node (this host, 2 CPUs), ports chosen at random so two runs do not collide.
HOST=$(hostname -s)
PORT=$((20000 + RANDOM % 9000))
mkdir -p "$S/state" "$S/spool"
export SLURM_CONF=$S/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=strmtest
SlurmctldHost=$HOST
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$M/munge.socket
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/slurmctld.log
SlurmdLogFile=$S/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
NodeName=$HOST CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -i -f "$SLURM_CONF" >"$S/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N "$HOST" -f "$SLURM_CONF" >"$S/slurmd.out" 2>&1 &
pids+=($!)
ready=0
for _ in $(seq 150); do
  kill -0 "${pids[1]}" 2>/dev/null || { logtail "$S/slurmctld.log"; logtail "$S/slurmctld.out"; fail "slurmctld exited (log above)"; }
  kill -0 "${pids[2]}" 2>/dev/null || { logtail "$S/slurmd.log"; logtail "$S/slurmd.out"; fail "slurmd exited (log above)"; }
  if sinfo -h -o %T 2>/dev/null | grep -qx idle; then ready=1; break; fi
  sleep 0.2
done
[ $ready = 1 ] || { logtail "$S/slurmctld.log"; logtail "$S/slurmd.log"; fail "node $HOST never became idle in 30 s"; }
echo "slurm test: munged, slurmctld and slurmd up (pids ${pids[*]}), node $HOST idle"

# The sweep: 8 fixed-clock nav2d trials (one search thread each, so every row repeats).
cat >"$S/spec.json" <<'SPEC'
{"name": "slurm-test", "scenario": "nav2d", "seeds": {"first": 1, "count": 4},
 "variants": ["full-serial", "no-bidirectional"],
 "params": {"n0": 300, "clock": "fixed", "fixed_period_ms": 200, "time_cap_s": 30}}
SPEC
"$STRM" slurm "$S/spec.json" --out "$S/job" --shards 4 --time 10:00 --submit
"$STRM" sweep "$S/spec.json" --output "$S/local" --quiet
done_=0
for _ in $(seq 600); do
  if [ -z "$(squeue -h 2>/dev/null)" ]; then done_=1; break; fi
  sleep 1
done
[ $done_ = 1 ] || { squeue; fail "jobs still queued or running after 600 s"; }
[ -f "$S/job/merged/trials.csv" ] || {
  for f in "$S"/job/logs/*.log; do logtail "$f"; done
  logtail "$S/slurmctld.log"; fail "no merged run folder (logs above)"; }
"$STRM" status "$S"/job/shards/*
cat "$S/job/logs/merge.log"

python3 - "$S/local" "$S/job/merged" <<'PY'
import csv, sys
WALL = {"update_mean_ms", "update_median_ms", "update_p95_ms", "update_max_ms", "search_mean_ms",
        "expand_mean_ms", "reevaluate_mean_ms", "initial_roadmap_ms", "learn_ms", "trial_wall_s",
        "wall_ms", "expand_ms", "reevaluate_ms", "search_ms"}
def rows(path):
    with open(path, newline="") as f:
        r = list(csv.DictReader(f))
    return [{k: v for k, v in row.items() if k not in WALL} for row in r]
local, merged = sys.argv[1], sys.argv[2]
for name in ("trials.csv", "cycles.csv"):
    a, b = rows(f"{local}/{name}"), rows(f"{merged}/{name}")
    if a != b:
        print(f"slurm test: FAIL: {name}: merged rows differ from the one-process run "
              f"({len(b)} vs {len(a)} rows)", file=sys.stderr)
        sys.exit(1)
    print(f"slurm test: {name}: {len(a)} rows equal to the one-process run (wall times excluded)")
PY
for f in summary.md meta.json; do [ -f "$S/job/merged/$f" ] || fail "merged folder lacks $f"; done
echo "slurm test: PASS"
