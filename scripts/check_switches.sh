#!/usr/bin/env bash
# No `default:` in the project's switches: every switch is over one of the project's enums
# and names each enumerator, so that -Werror=switch lists every switch a new enumerator
# (a joint, a status, a design) must be handled in. Run by the tests (ctest -R switches).
set -euo pipefail
cd "$(dirname "$0")/.."
found=$(grep -rnE '^\s*default\s*:' core doe sensitivity engine studies paper app python --include='*.hpp' --include='*.cpp' || true)
if [[ -n $found ]]; then
  echo "$found"
  echo "switches: a default: hides the enumerators it does not name from -Werror=switch; name each one"
  exit 1
fi
echo "switches: none has a default:"
