#!/usr/bin/env bash
# Fetches the URDFs of the PyPI package example-robot-data into a cache
# outside the repository and prints the robots directory. Nothing of it is
# committed. Cache: $FDCC_CACHE_DIR or ~/.cache/fdcc.
set -euo pipefail
version=6.0.0
cache="${FDCC_CACHE_DIR:-$HOME/.cache/fdcc}/example-robot-data-$version"
robots="$cache/cmeel.prefix/share/example-robot-data/robots"
if [ ! -f "$robots/ur_description/urdf/ur5_robot.urdf" ]; then
  mkdir -p "$cache"
  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch"' EXIT
  python3 -m pip download --quiet --no-deps --only-binary=:all: "example-robot-data==$version" -d "$scratch" >&2
  python3 - "$scratch" "$cache" <<'PY'
import glob, sys, zipfile
wheel = glob.glob(sys.argv[1] + "/example_robot_data-*.whl")[0]
with zipfile.ZipFile(wheel) as z:
    for name in z.namelist():
        if name.endswith(".urdf"):
            z.extract(name, sys.argv[2])
PY
fi
echo "$robots"
