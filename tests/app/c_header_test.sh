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
  /* The node of x index 1, y index 2, z index 0, cable 2 (0-based 1). */
  printf("%d %d %d %d %.17g\n", CDPR_TABLE_NX, CDPR_TABLE_NY, CDPR_TABLE_NZ, CDPR_TABLE_CABLES, cdpr_corrections[0][2][1][1]);
  return 0;
}
C
"$cc" -std=c99 -Wall -Wextra -Werror -I"$dir/table" "$dir/read.c" -o "$dir/read" -lm
"$dir/read" > "$dir/out"
# corrections.csv: x fastest, so that node is row 1 + (1 + 5 * 2) = 12 of data; dl_2 is column 7.
expected=$(awk -F, 'NR == 13 { printf "%.17g", $7 }' "$dir/table/corrections.csv")
got=$(awk '{ print $5 }' "$dir/out")
grep -q "^5 5 5 4 " "$dir/out" || { echo "unexpected grid: $(cat "$dir/out")"; exit 1; }
if [ "$(printf '%.12g' "$got")" != "$(printf '%.12g' "$expected")" ]; then
  echo "header $got, CSV $expected"; exit 1
fi
echo "corrections.h compiles and matches corrections.csv ($got m)"
