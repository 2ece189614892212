#!/usr/bin/env bash
# The Python module (python/, rust/fdcc-py): builds the wheel with maturin,
# checks it (auditwheel: its platform tag and that it needs no library
# outside the manylinux set; the import's cost with python -X importtime),
# installs it in a fresh virtual environment and runs the pytest suite
# (python/tests: the bit identity with the C ABI, bad input, the no-jump
# rule, the MuJoCo experiments), and on Python 3.8 (without MuJoCo); the
# rospy node of docs/python.md; then the README's set-up command (pip
# install ./python in a fresh venv) and its example as written; last the
# call cost against the C ABI's, same run, into BUILD/measured/.
#
# Usage: tests/python/run.sh BUILD   (a CMake build directory with libfdcc.so)
# The wheel is linked by Zig (PyPI ziglang) for manylinux2014 (glibc 2.17).
# Debian's Python (the pyenv one breaks nothing here, but one interpreter
# for every venv keeps the run reproducible); PyPI: maturin, auditwheel,
# ziglang, pytest, numpy, mujoco, matplotlib.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=$(cd "${1:?usage: tests/python/run.sh BUILD}" && pwd)
PY=/usr/bin/python3
WORK=build/python
rm -rf "$WORK"
mkdir -p "$WORK" "$BUILD/measured"

"$PY" -m venv "$WORK/build-venv"
# Pinned: a new Zig has broken Rust's linking through it before.
"$WORK/build-venv/bin/pip" install -q --disable-pip-version-check maturin==1.16.0 auditwheel==6.8.2 ziglang==0.17.1
# Linked by Zig against glibc 2.17 (manylinux2014): the wheel installs on
# every Linux a ROS 1 cell runs (Ubuntu 18.04 has glibc 2.27).
(cd python && PATH="$PWD/../$WORK/build-venv/bin:$PATH" ../"$WORK"/build-venv/bin/maturin build \
  --release --locked -q --zig --compatibility manylinux_2_17 -o ../"$WORK"/wheels)
wheel=$(ls "$WORK"/wheels/fdcc-*.whl)
# The README's set-up command (pip install ./python in a fresh venv) builds
# the module from source again: a few minutes of cargo, run beside the
# suites below and waited for before the README's example.
"$PY" -m venv "$WORK/readme-venv"
# (niced: the rospy node below runs in real time.)
nice -n 10 "$WORK/readme-venv/bin/pip" install -q --disable-pip-version-check ./python > "$WORK/readme-install.log" 2>&1 &
readme_install=$!
# A failure below ends the script: the build with it.
trap 'kill "$readme_install" 2> /dev/null || true' EXIT
echo "python: built $(basename "$wheel") ($(du -k "$wheel" | cut -f1) KiB)"
# The wheel links only what every manylinux2014 system has.
"$WORK/build-venv/bin/auditwheel" show "$wheel" | tee "$WORK/auditwheel.txt"
# (auditwheel wraps its lines: joined first.)
tr -s ' \n' ' ' < "$WORK/auditwheel.txt" > "$WORK/auditwheel-joined.txt"
grep -q 'consistent with the following platform tag: "manylinux_2_17_x86_64"' "$WORK/auditwheel-joined.txt"
if grep -q 'external shared libraries are required' "$WORK/auditwheel-joined.txt"; then
  echo "python: the wheel needs a library outside the manylinux policy" >&2
  exit 1
fi

"$PY" -m venv "$WORK/test-venv"
V="$WORK/test-venv/bin"
# MuJoCo pinned: the contact grid's verdicts are physics, and they move
# between MuJoCo's versions (3.3.0 settles one stiff-servo cell slower with
# the stabilizer than without; docs/python.md).
"$V/pip" install -q --disable-pip-version-check "$wheel" pytest mujoco==4.2.0 matplotlib
# The import's cost (microseconds, cumulative, of the package itself).
(cd "$WORK" && test-venv/bin/python -X importtime -c "import fdcc" 2> importtime.txt)
awk -F'|' '/ fdcc$/ {gsub(/ /, "", $2); print "python: import fdcc takes " $2 " us (python -X importtime, cumulative)"}' \
  "$WORK/importtime.txt"
# From outside the source tree: the installed wheel is what is tested.
(cd "$WORK" && FDCC_LIBRARY="$BUILD/libfdcc.so" FDCC_MUJOCO_REPORT="$PWD/mujoco-report" \
  test-venv/bin/pytest -q -p no:cacheprovider ../../python/tests)

# Python 3.8 (ROS Noetic's, from pyenv): the same wheel (abi3 from 3.8)
# and its tests but the MuJoCo experiments (MuJoCo 3.3 needs Python 3.9).
PY38=$(ls -d "${PYENV_ROOT:-$HOME/.pyenv}"/versions/3.8.*/bin/python3.8 2>/dev/null | sort -V | tail -n 1 || true)
if [ ! -x "$PY38" ]; then
  echo "python: no Python 3.8 under pyenv (${PYENV_ROOT:-$HOME/.pyenv}/versions)" >&2
  exit 1
fi
"$PY38" -m venv "$WORK/py38-venv"
"$WORK/py38-venv/bin/pip" install -q --disable-pip-version-check "$wheel" pytest
echo "python: testing on $("$WORK/py38-venv/bin/python" --version)"
(cd "$WORK" && FDCC_LIBRARY="$BUILD/libfdcc.so" FDCC_WITHOUT_MUJOCO=1 \
  py38-venv/bin/pytest -q -p no:cacheprovider ../../python/tests)

# docs/python.md's rospy node as written, with Debian's rospy (a venv with
# the system's packages and the wheel), a roscore and a simulated arm.
"$PY" -m venv --system-site-packages "$WORK/ros-venv"
"$WORK/ros-venv/bin/pip" install -q --disable-pip-version-check "$wheel"
PATH="/usr/bin:$PATH" ROS_HOME="$PWD/$WORK/ros_home" "$WORK/ros-venv/bin/python" tests/python/rospy_node.py \
  docs/python.md robots/ur10.urdf

# The README: one command installs it in a fresh venv; its example runs.
# (Started above, beside the suites: it builds the module from source.)
if ! wait "$readme_install"; then
  cat "$WORK/readme-install.log"
  echo "python: the README's pip install ./python failed" >&2
  exit 1
fi
"$WORK/readme-venv/bin/python" tests/python/readme_example.py README.md

# The call cost, from Python and through the C ABI, one after the other.
cc -O2 -Wall -Wextra -Werror -std=c99 -D_POSIX_C_SOURCE=199309L -Iinclude python/benches/update_cost.c \
  -L"$BUILD" -lfdcc -Wl,-rpath,"$BUILD" -o "$WORK/update_cost"
{
  echo "# one update call, $(date -u +%Y-%m-%d), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
  "$WORK/update_cost" robots/ur10.urdf
  "$V/python" python/benches/update_cost.py robots/ur10.urdf
} | tee "$BUILD/measured/python_update_cost.txt"
