#!/usr/bin/env bash
# Builds the Debian packages libfdcc<ABI> and libfdcc-dev into build/deb/
# (needs cargo, cmake, ninja, g++ and dpkg-dev), and checks them with lintian.
#   bash packaging/build-debs.sh [build dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/deb}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
  -DFDCC_BUILD_TESTS=OFF -DFDCC_BUILD_ROS=OFF > /dev/null
cmake --build "$build"
rm -f "$build"/*.deb
(cd "$build" && cpack -G DEB > cpack.log) || { cat "$build/cpack.log"; exit 1; }
# CPack (3.25) adds postinst/postrm scripts calling ldconfig to a package
# with a shared library; the package's ldconfig trigger does that job, as
# Debian policy wants, so they are taken out again.
for deb in "$build"/libfdcc[0-9]*.deb; do
  tree="$build/unpacked"
  rm -rf "$tree"
  dpkg-deb -R "$deb" "$tree"
  rm -f "$tree/DEBIAN/postinst" "$tree/DEBIAN/postrm"
  dpkg-deb --root-owner-group -Zxz --build "$tree" "$deb" > /dev/null
  rm -rf "$tree"
done
ls "$build"/*.deb
# Tags lintian may print that are explained (packaging/lintian-explained.txt).
explained=$(grep -v '^#' packaging/lintian-explained.txt | cut -d' ' -f1 | paste -sd, -)
lintian --fail-on error,warning --suppress-tags "$explained" --tag-display-limit 0 "$build"/*.deb
echo "debs: lintian clean (explained: $explained)"
