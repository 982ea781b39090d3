#!/usr/bin/env bash
# Installs what cdpr needs on Debian 12 (only the packages that are missing), then
# configures a Release build in ./build and builds the cdpr executable (the tests and the
# Python module are built by scripts/test.sh). Safe to run again.
#   --with-reliability   also clang and its sanitizer and libFuzzer runtimes, and clang 15
#                        for ThreadSanitizer (scripts/reliability.sh, docs/reliability.md)
#   --with-slurm         also Slurm and munge, with Slurm's PMIx plugin (scripts/slurm_smoke.sh,
#                        docs/cluster.md)
set -euo pipefail
cd "$(dirname "$0")/.."

# One apt call for everything, tests included: a second configuration after more packages
# arrive would rebuild the engine (MPI) and add the Python module anyway.
packages=(build-essential cmake ccache libeigen3-dev libceres-dev libtbb-dev libfmt-dev catch2
          nlohmann-json3-dev libcli11-dev gnuplot-nox libboost-math-dev libboost-random-dev libtomlplusplus-dev
          libmuparser-dev libopenmpi-dev openmpi-bin dpkg-dev libtinyxml2-dev libmd4c-html0-dev libjs-three
          python3-dev python3-numpy pybind11-dev python3-pytest python3-matplotlib chromium)
for option in "$@"; do
  case $option in
    --with-reliability) packages+=(clang libclang-rt-14-dev llvm clang-15 llvm-15) ;;
    # slurm-wlm-basic-plugins holds mpi_pmix.so, which `srun --mpi=pmix` needs.
    --with-slurm) packages+=(slurm-wlm slurm-wlm-basic-plugins munge) ;;
    *) echo "bootstrap: unknown option $option (--with-reliability, --with-slurm)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
# A unity build (several sources per translation unit: about half the time of one file per
# unit), through ccache when it is there (a rebuild after a pull recompiles what changed).
# CDPR_CMAKE_ARGS: more options for the configuration.
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# shellcheck disable=SC2086
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 \
  "${launcher[@]}" ${CDPR_CMAKE_ARGS:-}
cmake --build build -j"$jobs" --target cdpr
