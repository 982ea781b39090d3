#!/usr/bin/env bash
# The README's test command: builds what ./scripts/bootstrap.sh left out (the tests, the
# examples, the Python module), then runs the whole suite through CTest. Arguments go to
# ctest (e.g. -R plan, -LE mpi).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/CMakeCache.txt ] || { echo "error: no ./build: run ./scripts/bootstrap.sh first" >&2; exit 2; }
jobs=$(nproc 2>/dev/null || echo 2)
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs" "$@"
