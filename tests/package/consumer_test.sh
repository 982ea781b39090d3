#!/bin/sh
# Installs cdpr into a fresh prefix, builds examples/cpp against it with nothing but the
# prefix on CMAKE_PREFIX_PATH, runs both programs and checks what they print.
#   consumer_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1
source=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log"
test -f "$tmp/prefix/lib/cmake/cdpr/cdprConfig.cmake"
test -f "$tmp/prefix/lib/cmake/cdpr/cdprConfigVersion.cmake"
test -f "$tmp/prefix/include/cdpr/core/robot/robot.hpp"
# Nothing at the include root but the cdpr folder.
test "$(ls "$tmp/prefix/include")" = cdpr
test -x "$tmp/prefix/bin/cdpr"
test -f "$tmp/prefix/share/cdpr/plans/mass_fraction.toml"

# CMAKE_PREFIX_PATH only: no include directory or library path given by hand.
cmake -S "$source/examples/cpp" -B "$tmp/consumer" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  >"$tmp/configure.log"
cmake --build "$tmp/consumer" -j2 >"$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }

"$tmp/consumer/plan_example" >"$tmp/plan.txt"
cat "$tmp/plan.txt"
grep -q "I = J:h:r_p:M, resolution IV" "$tmp/plan.txt"
# Seven effects of the 2^(4-1) plan, each a finite number; the mean error is positive.
test "$(grep -cE '^[A-Za-z_:]+ +[-+][0-9]+\.[0-9]+ mm' "$tmp/plan.txt")" = 7
grep -qE "mean [0-9]+\.[0-9]+ mm" "$tmp/plan.txt"
if grep -qi "nan" "$tmp/plan.txt"; then echo "a NaN in the plan example"; exit 1; fi

"$tmp/consumer/sobol_example" >"$tmp/sobol.txt"
cat "$tmp/sobol.txt"
test "$(grep -cE '^(h|r_p|E) +S ' "$tmp/sobol.txt")" = 3
if grep -qi "nan" "$tmp/sobol.txt"; then echo "a NaN in the Sobol example"; exit 1; fi
# Each total index is at least its first-order index, up to the estimators' noise.
awk '/^(h|r_p|E) +S / { S = $3; ST = $7; if (ST < S - 0.05) { print "ST < S for " $1; exit 1 } }' "$tmp/sobol.txt"
echo "consumer built against the installed package and ran"
