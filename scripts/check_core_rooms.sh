#!/usr/bin/env bash
# The rooms of core/ stand in one order, from the ground up (docs/architecture.md): a file
# may include its own room and the rooms below it, never one above. Run by the tests
# (ctest -R layout); exits non-zero naming every include that runs upward, and every file
# of core/ that stands in no room.
set -euo pipefail
cd "$(dirname "$0")/.."

rooms=(support math cable robot model sag three_cable every_cable rigid compensation equilibrium workspace)
declare -A floor
for i in "${!rooms[@]}"; do floor[${rooms[$i]}]=$i; done

status=0
while IFS= read -r file; do
  room=$(cut -d/ -f2 <<<"$file")
  if [[ $file != core/*/* || -z ${floor[$room]+x} ]]; then
    echo "$file stands in no room of core/ (${rooms[*]})"
    status=1
    continue
  fi
  while IFS= read -r target; do
    [[ -z $target ]] && continue
    if [[ -z ${floor[$target]+x} ]]; then
      echo "$file includes core/$target/, which is no room"
      status=1
    elif (( floor[$target] > floor[$room] )); then
      echo "$file ($room/) includes core/$target/, a room above it: the order is ${rooms[*]}"
      status=1
    fi
  done < <(sed -nE 's/^#include "core\/([a-z_]+)\/.*/\1/p' "$file")
done < <(find core -name '*.hpp' -o -name '*.cpp' | sort)
[[ $status -eq 0 ]] && echo "core rooms: every include runs down the order ${rooms[*]}"
exit $status
