#!/usr/bin/env bash
# The rooms of the code base and what each may include (docs/architecture.md). Run by the
# tests (ctest -R layout); exits non-zero naming every include that crosses a wall.
set -euo pipefail
cd "$(dirname "$0")/.."

# room: the project folders its files may include from
declare -A allowed=(
  [core]="core"
  [doe]="doe"
  [sensitivity]="sensitivity"
  [engine]="engine"
  [studies]="core engine doe sensitivity studies"
  [paper]="core engine doe sensitivity studies paper"
  [app]="core engine doe sensitivity studies paper app"
  [python]="core engine studies python"
)
status=0
for room in "${!allowed[@]}"; do
  while IFS= read -r line; do
    file=${line%%:*}
    target=$(sed -E 's/.*#include "([^/"]+)\/.*/\1/' <<<"$line")
    if [[ " ${allowed[$room]} " != *" $target "* ]]; then
      echo "$file includes $target/: $room/ may include only ${allowed[$room]}"
      status=1
    fi
  done < <(grep -rHE '^#include "[a-z_]+/' "$room" --include='*.hpp' --include='*.cpp' || true)
  if [[ $room != app ]] && grep -rlE '#include <CLI/' "$room" --include='*.hpp' --include='*.cpp' >/dev/null; then
    echo "$room/ includes CLI11: only app/ may"
    status=1
  fi
done
[[ $status -eq 0 ]] && echo "layout: every room includes only what it may"
exit $status
