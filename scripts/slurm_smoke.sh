#!/usr/bin/env bash
# cdpr on a real scheduler: starts a single-node Slurm of its own (munged, slurmctld, slurmd,
# every file of theirs in one temporary folder, on loopback ports nobody listens on), submits
# scripts/cdpr_job.sbatch with 2 tasks and checks that
#   - plans/mass_fraction.toml and plans/tolerances_morris.toml --samples 6 write the same
#     bytes (diff -r) as one process, and that each job really ran as 2 MPI ranks;
#   - a job cancelled with scancel once a checkpoint exists, then submitted again (the job
#     script resumes from the checkpoint), writes the same bytes too.
# Usage: scripts/slurm_smoke.sh [CDPR_BINARY]   (default ./build/cdpr)
# KEEP=1 keeps the temporary folder (configuration, logs, outputs) and prints its path.
# Needs slurm-wlm and munge (scripts/bootstrap.sh --with-slurm); run as root (slurmd starts
# the job's processes). Nothing outside the temporary folder is written.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
cdpr=${1:-./build/cdpr}
[ -x "$cdpr" ] || { echo "slurm_smoke: no executable $cdpr" >&2; exit 2; }
cdpr=$(realpath "$cdpr")
for tool in munged slurmctld slurmd sbatch srun; do
  command -v "$tool" >/dev/null || { echo "slurm_smoke: $tool missing: scripts/bootstrap.sh --with-slurm" >&2; exit 2; }
done

work=$(mktemp -d "${TMPDIR:-/tmp}/cdpr-slurm-smoke.XXXXXX")
# munged refuses a socket in a folder others cannot traverse.
chmod 711 "$work"
mkdir -p "$work"/{munge,state,spool,log,tmp,tmpfs,out,one}
export SLURM_CONF=$work/slurm.conf
# OpenMPI's session folders of the ranks, which inherit the job's environment.
export TMPDIR=$work/tmp

stop_daemon() {
  local pid
  [ -s "$1" ] || return 0
  pid=$(cat "$1")
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 100); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null || true
}
cleanup() {
  local status=$?
  if [ -s "$work/slurmctld.pid" ] && kill -0 "$(cat "$work/slurmctld.pid")" 2>/dev/null; then
    # Our controller knows only our jobs: end any a failure left running before slurmd goes.
    squeue -h -o %i | xargs -r scancel 2>/dev/null || true
    for _ in $(seq 50); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  stop_daemon "$work/slurmd.pid"
  stop_daemon "$work/slurmctld.pid"
  stop_daemon "$work/munge/munged.pid"
  if [ -n "${KEEP:-}" ]; then
    echo "slurm_smoke: kept $work"
  else
    rm -rf "$work"
  fi
  exit "$status"
}
trap cleanup EXIT

# fail MESSAGE [FILE...]: the message, then the files and the daemons' logs.
fail() {
  echo "slurm_smoke: FAILED: $1" >&2
  shift
  for file in "$@" "$work"/log/{munged,slurmctld,slurmd}.log; do
    [ -f "$file" ] || continue
    echo "--- $file (last 30 lines)" >&2
    tail -n 30 "$file" >&2
  done
  exit 1
}
# free_port [TAKEN]: a loopback port no one answers on (bash's /dev/tcp: no iproute2 needed).
free_port() {
  local port
  for port in $(shuf -i 20000-60000 -n 100); do
    [ "$port" != "${1:-}" ] || continue
    (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null || { echo "$port"; return; }
  done
  fail "no free TCP port"
}
# wait_for SECONDS WHAT COMMAND...: until COMMAND succeeds, or fail naming WHAT.
wait_for() {
  local seconds=$1 what=$2
  local deadline=$((SECONDS + seconds))
  shift 2
  until "$@"; do
    [ "$SECONDS" -lt "$deadline" ] || fail "$what after $seconds s"
    sleep 0.2
  done
}

start=$SECONDS
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$work/munge/munge.key"
munged --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/log/munged.log" \
  --seed-file="$work/munge/munged.seed" || fail "munged did not start"

host=$(hostname -s)
user=$(id -un)
ctld_port=$(free_port)
slurmd_port=$(free_port "$ctld_port")
memory_mb=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
# No cgroups (proctrack/linuxproc, task/none) and no accounting: neither works in a container
# and neither is needed to run a job.
cat > "$SLURM_CONF" <<EOF
ClusterName=cdpr-smoke
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
TmpFS=$work/tmpfs
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
KillWait=10
# sbatch --wait polls after 2, 8, 32 s unless MinJobAge (how long a finished job stays known)
# is under 6 s: then every 2 s, and a 5 s job takes 6 s instead of 42.
MinJobAge=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$memory_mb State=UNKNOWN
PartitionName=smoke Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
node_idle() { [ "$(sinfo -h -N -o %t 2>/dev/null)" = idle ]; }
wait_for 60 "node $host not idle" node_idle
echo "slurm_smoke: Slurm $(sinfo -V | cut -d' ' -f2) up, node $host idle with $(nproc) CPUs ($((SECONDS - start)) s)"

job_script=$repo/scripts/cdpr_job.sbatch
# A single process: no launcher variables, so no MPI.
one_process() {
  local name=$1
  shift
  "$cdpr" run "$@" --quiet --out "$work/one/$name" >/dev/null 2>"$work/log/$name.one.err" ||
    fail "$name as one process" "$work/log/$name.one.err"
}
submit() {
  local name=$1 plan=$2
  shift 2
  sbatch --chdir="$repo" --export="ALL,CDPR=$cdpr" --job-name="cdpr-$name" \
    --output="$work/log/$name.job.log" "$@" "$job_script" "$plan" "$work/out/$name" "${options[@]}"
}
# Both ranks report themselves; two processes each running the whole plan alone would
# write the same bytes but print no such lines.
two_ranks() {
  { grep -q '^cdpr: rank 0 of 2:' "$1" && grep -q '^cdpr: rank 1 of 2:' "$1"; } ||
    fail "$1 does not show 2 ranks" "$1"
}
same_bytes() {
  local name=$1
  diff -r "$work/out/$name" "$work/one/$name" >"$work/log/$name.diff" ||
    fail "$name: 2 ranks under Slurm differ from 1 process" "$work/log/$name.diff"
  echo "slurm_smoke: $name: 2 ranks under Slurm == 1 process ($(find "$work/one/$name" -type f | wc -l) files)"
}
# check NAME PLAN [cdpr run options...]: one job of 2 tasks against one process.
check() {
  local name=$1 plan=$2 began=$SECONDS
  options=("${@:3}")
  submit "$name" "$plan" --wait --quiet || fail "job $name failed" "$work/log/$name.job.log"
  two_ranks "$work/log/$name.job.log"
  echo "slurm_smoke: $name: job done in $((SECONDS - began)) s"
  one_process "$name" "$plan" "${options[@]}"
  same_bytes "$name"
}

check mass_fraction plans/mass_fraction.toml
check tolerances_morris plans/tolerances_morris.toml --samples 6

# A plan of several seconds a rank (8 runs, each with a 10^5-point grid index) so that the
# job is still running when its first stage is checkpointed.
name=cancel
options=(--index-rule grid --points 100000)
checkpoint=$work/out/$name/.checkpoint
job=$(submit "$name" plans/mass_fraction.toml --parsable) || fail "sbatch $name"
job_state() { scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*' | cut -d= -f2; }
stage_written() {
  compgen -G "$checkpoint/stages.rank*.json" >/dev/null && return 0
  case $(job_state) in PENDING | CONFIGURING | RUNNING) return 1 ;; esac
  fail "job $job ended ($(job_state)) before any checkpoint" "$work/log/$name.job.log"
}
wait_for 300 "no checkpoint from job $job" stage_written
scancel "$job"
cancelled() { [ "$(job_state)" = CANCELLED ]; }
wait_for 30 "job $job not CANCELLED" cancelled
# The job is CANCELLED at once; its ranks may still be writing a stage until the node is
# idle again, and the job submitted next reads those files.
wait_for 60 "the ranks of job $job still running after scancel" node_idle
[ -d "$checkpoint" ] || fail "job $job left no checkpoint" "$work/log/$name.job.log"
kept=$(cd "$checkpoint" && echo stages.rank*.json)
stages=$(cat "$checkpoint"/stages.rank*.json | grep -o '"key":' | wc -l)
echo "slurm_smoke: $name: job $job cancelled mid-run, its checkpoint kept: $kept ($stages stages)"
mv "$work/log/$name.job.log" "$work/log/$name.cancelled.log"
check "$name" plans/mass_fraction.toml "${options[@]}"
grep -q '^cdpr_job: resuming from' "$work/log/$name.job.log" ||
  fail "the job submitted again did not resume" "$work/log/$name.job.log"
echo "slurm_smoke: all passed in $((SECONDS - start)) s"
