#!/bin/sh
# cdpr compensate --grid writes a C header a controller compiles (-Wall -Werror, C99) whose
# array holds the CSV's corrections. Usage: c_header_test.sh CDPR CC
set -eu
cdpr=$1
cc=$2
dir=$(mktemp -d "${TMPDIR:-/tmp}/cdpr_header_XXXXXX")
trap 'rm -rf "$dir"' EXIT
"$cdpr" compensate --grid 0.5 --box=-1,-1,1:1,1,2 --out "$dir/table" --quiet > "$dir/log"
cat > "$dir/read.c" <<'C'
#include <stdio.h>
#include "corrections.h"
int main(void) {
  /* The node (-0.5, -1, 1.5) m, x index 1, y index 0, z index 2, off CDPR4's symmetry lines (so
     that its commanded set is no tie), cable 1 (0-based 0, in every set there). */
  printf("%d %d %d %d %.17g\n", CDPR_TABLE_NX, CDPR_TABLE_NY, CDPR_TABLE_NZ, CDPR_TABLE_CABLES, cdpr_corrections[2][0][1][0]);
  return 0;
}
C
"$cc" -std=c99 -Wall -Wextra -Werror -I"$dir/table" "$dir/read.c" -o "$dir/read" -lm
"$dir/read" > "$dir/out"
# corrections.csv: x fastest, so that node is data row 1 + (1 + 5 * (0 + 5 * 2)) = 52 (line 53);
# dl_1 is column 6.
expected=$(awk -F, 'NR == 53 { printf "%.17g", $6 }' "$dir/table/corrections.csv")
case "$expected" in nan|-nan|"") echo "no correction at the node: $expected"; exit 1;; esac
got=$(awk '{ print $5 }' "$dir/out")
grep -q "^5 5 5 4 " "$dir/out" || { echo "unexpected grid: $(cat "$dir/out")"; exit 1; }
if [ "$(printf '%.12g' "$got")" != "$(printf '%.12g' "$expected")" ]; then
  echo "header $got, CSV $expected"; exit 1
fi
echo "corrections.h compiles and matches corrections.csv ($got m)"
