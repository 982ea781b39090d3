#!/usr/bin/env bash
# Soak: runs a study once without interruption, then again while killing it at random
# moments (SIGINT or SIGKILL, a bounded number of times), going on with --resume after each
# kill, and checks that the interrupted run ends with the same summary.json, and the same
# bytes in every output file, as the uninterrupted one.
#   scripts/soak.sh [--kills N] [--seed S] [--cdpr PATH] [-- STUDY ARGS...]
# Default: 6 kills (seed 1) of `cdpr study doe --points 20000` (7 s uninterrupted on 2 cores).
set -euo pipefail
kills=6 seed=1 cdpr=./build/cdpr
study=(study doe --points 20000)
while [ $# -gt 0 ]; do
  case "$1" in
    --kills) kills=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --cdpr) cdpr=$2; shift 2 ;;
    --) shift; study=("$@"); break ;;
    *) echo "soak: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
done
RANDOM=$seed
work=$(mktemp -d "${TMPDIR:-/tmp}/cdpr-soak.XXXXXX")
trap 'rm -rf "$work"' EXIT

now() { date +%s.%N; }
start=$(now)
"$cdpr" "${study[@]}" --quiet --out "$work/reference" >/dev/null
reference_seconds=$(awk "BEGIN { print $(now) - $start }")
echo "soak: ${study[*]}: $reference_seconds s uninterrupted; up to $kills kills (seed $seed)"

resume=() killed=0 finished=no
for ((round = 1; round <= kills; ++round)); do
  # A moment between 5 % and 80 % of the uninterrupted time, a signal at random.
  delay=$(awk "BEGIN { print $reference_seconds * (0.05 + 0.75 * $RANDOM / 32767) }")
  signal=$([ $((RANDOM % 2)) -eq 0 ] && echo INT || echo KILL)
  "$cdpr" "${study[@]}" --quiet --out "$work/soaked" "${resume[@]}" >"$work/round_$round.log" 2>&1 &
  pid=$!
  sleep "$delay"
  if kill -0 "$pid" 2>/dev/null; then
    kill -s "$signal" "$pid" 2>/dev/null || true
    code=0
    { wait "$pid"; } 2>/dev/null || code=$?  # (the shell's "Killed" notice is not news)
    echo "soak: round $round: SIG$signal after $delay s, exit $code"
    if [ "$code" -eq 0 ]; then finished=yes; break; fi  # it ended before the signal landed
    [ "$signal" = INT ] && [ "$code" -ne 130 ] && { cat "$work/round_$round.log"; echo "soak: Ctrl-C gave exit $code, not 130"; exit 1; }
    killed=$((killed + 1))
  else
    wait "$pid" || { cat "$work/round_$round.log"; echo "soak: round $round failed on its own"; exit 1; }
    echo "soak: round $round: finished within $delay s"
    finished=yes
    break
  fi
  resume=(--resume)
done
if [ "$finished" = no ]; then
  "$cdpr" "${study[@]}" --quiet --out "$work/soaked" --resume >"$work/last.log" 2>&1 ||
    { cat "$work/last.log"; echo "soak: the final --resume failed"; exit 1; }
fi
cmp -s "$work/reference/summary.json" "$work/soaked/summary.json" ||
  { diff "$work/reference/summary.json" "$work/soaked/summary.json" | head -20; echo "soak: summary.json differs"; exit 1; }
diff -r "$work/reference" "$work/soaked" >"$work/diff.txt" || { head -20 "$work/diff.txt"; echo "soak: outputs differ"; exit 1; }
echo "soak: $killed kills, resumed each time: summary.json and every output identical to the uninterrupted run"
