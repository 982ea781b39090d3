#!/usr/bin/env bash
# `cdpr run` over MPI ranks against one process (docs/cluster.md). Usage:
#   mpi_run_test.sh CASE CDPR MPIEXEC SOURCE_DIR
# CASE: same-bits-2 | same-bits-3 | points-shared-3 | killed-rank-resumes | resumed-on-fewer-ranks | stuck-rank-times-out | other-commands-refused
# Works in a temporary folder of its own, removed at the end.
set -uo pipefail
case_name=$1 cdpr=$2 mpiexec=$3 source=$4
work=$(mktemp -d "${TMPDIR:-/tmp}/cdpr-mpi-test.XXXXXX")
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
# Containers often forbid the cross-process reads of OpenMPI's shared-memory transport.
export OMPI_MCA_btl_vader_single_copy_mechanism=none
mpirun=("$mpiexec" --allow-run-as-root --oversubscribe)
[ "$(id -u)" -eq 0 ] || mpirun=("$mpiexec" --oversubscribe)
factorial="$source/plans/mass_fraction.toml"      # RW_max, RW_C, the index: two gathers
sampling="$source/plans/tolerances_morris.toml"   # batches of a sampling design
fail() { echo "FAIL: $*"; exit 1; }

# One process, 2 threads: the reference.
reference() { "$cdpr" run "$1" --out "$work/ref_$2" --quiet --threads 2 "${@:3}" >"$work/ref_$2.log" || fail "one process on $1"; }
same() { diff -r "$work/ref_$1" "$2" >"$work/diff.txt" || { head -20 "$work/diff.txt"; fail "$2 differs from one process"; }; }

case "$case_name" in
  same-bits-2 | same-bits-3)
    ranks=${case_name##*-}
    reference "$factorial" factorial
    reference "$sampling" sampling --samples 6
    "${mpirun[@]}" -np "$ranks" "$cdpr" run "$factorial" --out "$work/mpi_factorial" --quiet >"$work/f.log" 2>&1 ||
      { cat "$work/f.log"; fail "mpirun -np $ranks on $factorial"; }
    same factorial "$work/mpi_factorial"
    "${mpirun[@]}" -np "$ranks" "$cdpr" run "$sampling" --samples 6 --threads 1 --out "$work/mpi_sampling" --quiet >"$work/s.log" 2>&1 ||
      { cat "$work/s.log"; fail "mpirun -np $ranks on $sampling"; }
    same sampling "$work/mpi_sampling"
    grep -q "$ranks ranks" "$work/f.log" || fail "rank 0 did not report $ranks ranks"
    echo "np $ranks: factorial and sampling outputs identical to one process"
    ;;
  points-shared-3)
    # Two runs on three ranks: every rank takes every run and the points are shared out.
    cat >"$work/two_runs.toml" <<'PLAN'
name = "two-runs"
robot = "cdpr4"
[rw_max]
spacing = 0.1
[design]
type = "full"
[[factor]]
name = "J"
parameter = "pulley.joint"
levels = ["sr", "dr"]
[[response]]
name = "index"
kind = "global_index"
region = "rw_c"
points = 8000
[[response]]
name = "rw_max"
kind = "rw_max_volume"
[[response]]
name = "fast"
kind = "global_index"
region = { min = [-2.0, -2.0, 0.2], max = [2.0, 2.0, 3.8] }
rule = "fast"
PLAN
    reference "$work/two_runs.toml" two
    "${mpirun[@]}" -np 3 "$cdpr" run "$work/two_runs.toml" --out "$work/mpi_two" --quiet >"$work/t.log" 2>&1 ||
      { cat "$work/t.log"; fail "mpirun -np 3 on two runs"; }
    same two "$work/mpi_two"
    echo "two runs on 3 ranks (points shared): identical to one process"
    ;;
  killed-rank-resumes)
    reference "$factorial" factorial
    # Rank 1 dies right after it stored its second stage: the job ends, naming the rank.
    CDPR_FAULT=kill CDPR_FAULT_RANK=1 CDPR_FAULT_AFTER_STAGES=2 \
      "${mpirun[@]}" -x CDPR_FAULT -x CDPR_FAULT_RANK -x CDPR_FAULT_AFTER_STAGES -np 2 "$cdpr" run "$factorial" \
      --out "$work/mpi" --quiet >"$work/killed.log" 2>&1 && fail "the job with a killed rank succeeded"
    grep -qi "rank 1" "$work/killed.log" || { cat "$work/killed.log"; fail "the message does not name rank 1"; }
    kept=$(grep -o '"key":' "$work/mpi/.checkpoint/stages.rank1.json" | wc -l)
    [ "$kept" -eq 2 ] || fail "rank 1's checkpoint holds $kept stages, not the 2 it finished"
    "${mpirun[@]}" -np 2 "$cdpr" run "$factorial" --out "$work/mpi" --resume --quiet >"$work/resumed.log" 2>&1 ||
      { cat "$work/resumed.log"; fail "--resume after the kill"; }
    same factorial "$work/mpi"
    echo "killed rank 1 after 2 stages (kept), resumed: identical to one process"
    ;;
  resumed-on-fewer-ranks)
    reference "$factorial" factorial
    # Three ranks, rank 2 killed after its first stage; resumed on two: stages are found
    # whichever rank computed them.
    CDPR_FAULT=kill CDPR_FAULT_RANK=2 CDPR_FAULT_AFTER_STAGES=1 \
      "${mpirun[@]}" -x CDPR_FAULT -x CDPR_FAULT_RANK -x CDPR_FAULT_AFTER_STAGES -np 3 "$cdpr" run "$factorial" \
      --out "$work/mpi" --quiet >"$work/killed.log" 2>&1 && fail "the job with a killed rank succeeded"
    [ -f "$work/mpi/.checkpoint/stages.rank2.json" ] || fail "rank 2 kept no checkpoint"
    "${mpirun[@]}" -np 2 "$cdpr" run "$factorial" --out "$work/mpi" --resume --quiet >"$work/resumed.log" 2>&1 ||
      { cat "$work/resumed.log"; fail "--resume on 2 ranks"; }
    same factorial "$work/mpi"
    echo "killed on 3 ranks, resumed on 2: identical to one process"
    ;;
  stuck-rank-times-out)
    start=$(date +%s)
    CDPR_FAULT=stall CDPR_FAULT_RANK=1 CDPR_FAULT_AFTER_STAGES=1 \
      "${mpirun[@]}" -x CDPR_FAULT -x CDPR_FAULT_RANK -x CDPR_FAULT_AFTER_STAGES -np 2 "$cdpr" run "$factorial" \
      --out "$work/mpi" --quiet --rank-timeout 3 >"$work/stuck.log" 2>&1 && fail "the job with a stuck rank succeeded"
    took=$(($(date +%s) - start))
    grep -q "rank 0 of 2: waited" "$work/stuck.log" || { cat "$work/stuck.log"; fail "no timeout message from rank 0"; }
    [ "$took" -lt 120 ] || fail "the stuck job took $took s to end"
    echo "a stuck rank ended the job in $took s: $(grep 'waited' "$work/stuck.log" | head -1)"
    ;;
  other-commands-refused)
    "${mpirun[@]}" -np 2 "$cdpr" point --at 0,0,1 >"$work/point.log" 2>&1 && fail "cdpr point ran under mpirun -np 2"
    grep -q "only \`cdpr run PLAN.toml\` is distributed" "$work/point.log" || { cat "$work/point.log"; fail "no clear message"; }
    echo "cdpr point under mpirun -np 2 refused"
    ;;
  *) fail "unknown case $case_name" ;;
esac
