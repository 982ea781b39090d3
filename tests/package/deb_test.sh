#!/bin/sh
# Builds the Debian package with cpack into a temporary folder, extracts it with dpkg-deb,
# runs the extracted cdpr, and checks the dependencies it declares are Debian packages.
#   deb_test.sh BUILD_DIR WITH_PYTHON(ON|OFF)
set -eu
build=$1
with_python=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp" >"$tmp/cpack.log" || { cat "$tmp/cpack.log"; exit 1; }
deb=$(ls "$tmp"/cdpr_*.deb)
echo "package: $(basename "$deb")"
dpkg-deb -x "$deb" "$tmp/root"

"$tmp/root/usr/bin/cdpr" --version | tee "$tmp/version.txt"
grep -qE "^cdpr [0-9]+\.[0-9]+\.[0-9]+ \(git [^)]+\), .+, Release" "$tmp/version.txt"
"$tmp/root/usr/bin/cdpr" point --at 0.5,0.5,1 --json >"$tmp/point.json"
python3 -c "import json, sys; p = json.load(open(sys.argv[1])); assert p['feasible'], p" "$tmp/point.json"
test -f "$tmp/root/usr/lib/cmake/cdpr/cdprConfig.cmake"
# The Python package where Debian's python3 looks for packaged modules.
if [ "$with_python" = ON ]; then
  PYTHONPATH="$tmp/root/usr/lib/python3/dist-packages" /usr/bin/python3 -B -c \
    "import cdpr; r = cdpr.Robot.preset('cdpr4'); print('python module from the .deb:', r.name)"
fi

depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
# The runtime libraries the executable links (Ceres is linked statically on Debian 12, its
# own dependencies such as glog appear instead), found by dpkg-shlibdeps, not written by hand.
for lib in libc6 libstdc++6 libtbb12 libfmt9 libgoogle-glog; do
  echo "$depends" | grep -q "$lib" || { echo "Depends lacks $lib"; exit 1; }
done
# Every declared dependency is a package this Debian has installed.
echo "$depends" | tr ',' '\n' | sed 's/(.*//; s/|.*//; s/ //g' | while read -r package; do
  dpkg-query -W -f='${Status}\n' "$package" | grep -q "install ok installed" || { echo "$package is not installed"; exit 1; }
done
echo "the .deb extracts and runs"
