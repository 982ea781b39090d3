#!/usr/bin/env bash
# Benchmark of `cdpr run` over MPI, measured in one run of this script on one machine:
# 1 rank × 2 threads against 2 ranks × 1 thread on the same plan (target: within 10 %),
# whether both wrote the same bytes, and the cost of the gathers (the smallest time a rank
# spent in collectives: the last rank to arrive waits for nothing but the transfer).
# Usage: scripts/bench_mpi.sh [PLAN.toml [cdpr run options...]]
# Default: plans/e_per_cable_sr.toml --samples 256 (1536 robots, each with its global index).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -eq 0 ]; then
  plan=plans/e_per_cable_sr.toml options=(--samples 256)
else
  plan=$1 options=("${@:2}")
fi
cdpr=./build/cdpr
mpirun=(mpirun --oversubscribe)
[ "$(id -u)" -ne 0 ] || mpirun+=(--allow-run-as-root)
work=$(mktemp -d "${TMPDIR:-/tmp}/cdpr-bench-mpi.XXXXXX")
trap 'rm -rf "$work"' EXIT

seconds() { date +%s.%N; }
calc() { awk "BEGIN { print $1 }"; }
start=$(seconds)
"$cdpr" run "$plan" "${options[@]}" --threads 2 --quiet --out "$work/threads" >/dev/null
threads=$(calc "$(seconds) - $start")
start=$(seconds)
"${mpirun[@]}" -np 2 "$cdpr" run "$plan" "${options[@]}" --threads 1 --quiet --out "$work/ranks" >/dev/null 2>"$work/ranks.err"
ranks=$(calc "$(seconds) - $start")
same=no
diff -rq "$work/threads" "$work/ranks" >/dev/null && same=yes
gather=$(grep -o '[0-9.]* s in collectives' "$work/ranks.err" | awk '{print $1}' | sort -g | head -1)
bytes=$(grep -o '[0-9]* bytes received' "$work/ranks.err" | awk '{print $1}' | sort -g | tail -1)
echo "plan: $plan ${options[*]}"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
printf '1 rank x 2 threads : %8.2f s\n' "$threads"
printf '2 ranks x 1 thread : %8.2f s  (%.3f x the threads run)\n' "$ranks" "$(calc "$ranks / $threads")"
printf 'gathers            : %8.3f s for %s bytes (the cheapest rank'"'"'s time in collectives)\n' "$gather" "$bytes"
echo "same bytes written : $same"
