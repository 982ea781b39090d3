#!/usr/bin/env bash
# The reliability checks of CI (docs/reliability.md), each runnable alone:
#   1. the whole test suite built with clang under AddressSanitizer and
#      UndefinedBehaviorSanitizer (./build-sanitize), failing on the first report;
#   2. every libFuzzer target of tests/fuzz for a bounded time from its seed corpus;
#   3. a short soak of scripts/soak.sh on the Release build (./build);
#   4. the engine's, the sensitivity and the studies' suites (evaluation, checkpoints, sweeps,
#      plans, with TBB threads) built with clang under ThreadSanitizer (./build-tsan), failing
#      on the first report, then two planted races that it must report.
# Usage: scripts/reliability.sh [--fuzz-seconds N] [--soak-kills K] [--only sanitize|fuzz|soak|tsan]
# Needs: scripts/bootstrap.sh --with-reliability (clang, its runtimes), ./build for the soak.
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds=10 soak_kills=3 only=
while [ $# -gt 0 ]; do
  case "$1" in
    --fuzz-seconds) fuzz_seconds=$2; shift 2 ;;
    --soak-kills) soak_kills=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    *) echo "reliability: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
done
jobs=$(nproc 2>/dev/null || echo 2)
san=${CDPR_SANITIZE_DIR:-build-sanitize}
export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
step() { [ -z "$only" ] || [ "$only" = "$1" ]; }
seconds_since() { echo $(($(date +%s) - $1)); }

if step sanitize || step fuzz; then
  start=$(date +%s)
  # A unity build: the sanitizers slow the compiler down, and most of its time goes to the
  # same Eigen, Ceres and Catch2 headers in every file.
  CC=clang CXX=clang++ cmake -S . -B "$san" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g0" \
    -DCDPR_SANITIZE=ON -DCDPR_FUZZ=ON -DCDPR_WITH_PYTHON=OFF -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 >/dev/null
  cmake --build "$san" -j"$jobs"
  echo "reliability: sanitized build in $(seconds_since "$start") s"
fi

if step sanitize; then
  start=$(date +%s)
  # OpenMPI's own allocations outlive MPI_Finalize: the MPI tests run in the Release suite.
  # Every other test runs here; the slowest take a smaller resolution (tests/sanitized.hpp).
  ctest --test-dir "$san" --output-on-failure -j"$jobs" -LE mpi
  echo "reliability: the suite under ASan + UBSan passed in $(seconds_since "$start") s"
fi

if step fuzz; then
  for target in robot_file plan_file checkpoint_file stage_file numbers caspr_file; do
    corpus=$(mktemp -d "${TMPDIR:-/tmp}/cdpr-corpus.XXXXXX")
    seeds=(tests/fuzz/corpus/$target)
    [ "$target" = plan_file ] && seeds+=(plans)
    # New inputs go to the scratch corpus; a crash is written as crash-* in $san/fuzz-crashes.
    mkdir -p "$san/fuzz-crashes"
    if ! "$san/tests/fuzz/fuzz_$target" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
         -artifact_prefix="$san/fuzz-crashes/$target-" -print_final_stats=1 "$corpus" "${seeds[@]}" \
         >"$san/fuzz-$target.log" 2>&1; then
      tail -40 "$san/fuzz-$target.log"
      for crash in "$san"/fuzz-crashes/"$target"-*; do
        echo "reliability: $target crashed on $crash (base64 below); add it to tests/fuzz/regressions/$target/"
        base64 "$crash"
      done
      exit 1
    fi
    runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$san/fuzz-$target.log" | awk '{print $2}')
    echo "reliability: fuzz_$target: ${runs:-?} inputs in $fuzz_seconds s, no crash"
    rm -rf "$corpus"
  done
fi

if step soak; then
  scripts/soak.sh --kills "$soak_kills"
fi

if step tsan; then
  start=$(date +%s)
  tsan=${CDPR_TSAN_DIR:-build-tsan}
  # Only the libraries and the suites whose code runs on TBB's threads; no MPI (OpenMPI's own
  # threads are not instrumented), no Python. Clang 15: clang 14's TSan runtime reads the
  # symbolizer's answer into a fixed 16 kB buffer, which the long names of nlohmann::json's
  # inlined frames overflow ("Symbolizer buffer too small"); the frames it then cannot name
  # escape tests/tsan.supp, so a TBB-internal report passed or failed from one run to the next.
  # Without the symbolizer no frame has a name, no suppression matches, and the first TBB
  # report stops the step: say so before building.
  symbolizer=/usr/lib/llvm-15/bin/llvm-symbolizer
  if [ ! -x "$symbolizer" ]; then
    echo "reliability: $symbolizer is missing (package llvm-15: scripts/bootstrap.sh --with-reliability)" >&2
    exit 1
  fi
  CC=clang-15 CXX=clang++-15 cmake -S . -B "$tsan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCDPR_SANITIZE=thread -DCDPR_WITH_PYTHON=OFF -DCDPR_WITH_MPI=OFF -DCMAKE_UNITY_BUILD=ON \
    -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 >/dev/null
  cmake --build "$tsan" -j"$jobs" --target engine_tests sensitivity_tests studies_tests
  echo "reliability: ThreadSanitizer build in $(seconds_since "$start") s"
  start=$(date +%s)
  export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/tests/tsan.supp external_symbolizer_path=$symbolizer"
  suites=(engine/engine_tests sensitivity/sensitivity_tests studies/studies_tests)
  for suite in "${suites[@]}"; do
    log="$tsan/$(basename "$suite").log"
    "$tsan/tests/$suite" --reporter compact >"$log" 2>&1 || { tail -80 "$log"; exit 1; }
    echo "reliability: $(basename "$suite") under ThreadSanitizer: $(grep -E '^(Passed|All tests)' "$log")"
  done
  # The canaries race on purpose: TSan must report them, or the clean runs above prove nothing
  # (an annotation or a suppression hiding cdpr's own races would make them pass too).
  for suite in engine/engine_tests sensitivity/sensitivity_tests; do
    log="$tsan/$(basename "$suite")-canary.log"
    if "$tsan/tests/$suite" "[tsan_canary]" >"$log" 2>&1 || ! grep -q 'SUMMARY: ThreadSanitizer: data race .*_test.cpp' "$log"; then
      tail -40 "$log"
      echo "reliability: ThreadSanitizer did not report the race of $suite [tsan_canary]" >&2
      exit 1
    fi
    echo "reliability: $(basename "$suite") [tsan_canary]: the planted race reported ($(grep -m1 'SUMMARY' "$log" | sed 's/.*race \([^ ]*\).*/\1/'))"
  done
  echo "reliability: ThreadSanitizer suites passed in $(seconds_since "$start") s"
fi
