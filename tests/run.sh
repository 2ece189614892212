#!/usr/bin/env bash
# Runs every check and test of the project on a fresh machine (Debian, root
# or sudo for apt). This is the README's test command; .ci/run calls it.
#
# 1. installs what the C/C++ side needs (apt: cmake, ninja, gtest, valgrind,
#    pkg-config, Orocos KDL, kdl_parser, urdfdom, Eigen; cargo: cbindgen
#    0.29) unless already present; the KDL oracle fetches the PyPI package
#    example-robot-data into ~/.cache/fdcc (not the repository);
# 2. Rust: fmt, clippy -D warnings, rustdoc -D warnings, cargo test;
# 3. the committed header equals a fresh cbindgen run;
# 4. CMake build, ctest (contract tests, C99 check, examples, install +
#    find_package, KDL oracle), the C ABI tests under valgrind memcheck, and
#    a second build of everything under AddressSanitizer +
#    UndefinedBehaviorSanitizer;
# 5. the Python module (tests/python/run.sh): the wheel built with maturin
#    and checked (auditwheel, import time), installed in a fresh venv, its
#    pytest suite (bit identity with the C ABI, bad input, the no-jump
#    rule, the MuJoCo experiments; PyPI: maturin, auditwheel, pytest,
#    numpy, mujoco, matplotlib), the README's `pip install ./python` and
#    example, and the call cost against the C ABI's;
# 6. the ABI check against abi/ (tests/abi/check.sh; abigail-tools), and
#    the Debian packages built for glibc 2.27 (Zig and cargo-zigbuild from
#    PyPI, into ~/.cache/fdcc), checked with lintian, installed on this
#    machine, used without cargo (examples, the program, the catkin
#    package) and removed; packages of theirs installed before are put back
#    (tests/packages/run.sh; lintian, dpkg-dev, dpkg-repack, file, python3-venv);
# 7. a bounded libFuzzer run of the URDF loader and of ABI call sequences
#    (tests/fuzz/run.sh; clang, libclang-rt-14-dev).
set -euo pipefail
cd "$(dirname "$0")/.."
# Each section says how far into the run it starts (where the time goes).
section() { echo "== $* [$((SECONDS / 60))m$((SECONDS % 60))s]"; }

APT_PACKAGES=(cmake ninja-build g++ libgtest-dev valgrind pkg-config
  liborocos-kdl-dev libkdl-parser-dev liburdfdom-dev libeigen3-dev libconsole-bridge-dev
  clang libclang-rt-14-dev
  # ABI check and Debian packages
  abigail-tools lintian dpkg-dev dpkg-repack file python3-venv
  # ROS 1 (Debian's packages; no ros_control: tests/ros_control_api/ stands in)
  libroscpp-dev pluginlib-dev libclass-loader-dev libnodeletlib-dev libnodelet-dev libnodeletlib-tools
  liburdf-dev libgeometry-msgs-dev libsensor-msgs-dev libstd-msgs-dev libstd-srvs-dev
  libtrajectory-msgs-dev libtf2-ros-dev libdynamic-reconfigure-config-init-mutex-dev libdiagnostic-updater-dev
  python3-rosmaster python3-roslaunch python3-rostest librostest-dev catkin rosbash
  # the RViz demo and its headless test (screenshots compared with PIL)
  libinteractive-markers-dev libvisualization-msgs-dev ros-robot-state-publisher rviz xvfb xauth libgl1-mesa-dri imagemagick
  python3-rospy python3-tf2-ros python3-visualization-msgs python3-geometry-msgs python3-std-srvs python3-pil
  python3-rostopic python3-rosservice
  # the stand-ins' messages (tests/ros_control_api, tests/control_msgs_api):
  # the generators and the definitions of the messages they use
  python3-gencpp python3-genpy ros-std-msgs ros-geometry-msgs ros-trajectory-msgs ros-actionlib-msgs
  python3-trajectory-msgs python3-actionlib-msgs
  # follow_joint_trajectory (actionlib's server in the controllers, its
  # client in tests/ros/trajectory_action_test.cpp; control_msgs stands in)
  libactionlib-dev libactionlib-msgs-dev
  # the rospy node of docs/python.md (tests/python/rospy_node.py)
  python3-sensor-msgs
  # a hung ROS test prints its stacks (HangWatch in tests/ros/ros_test_support.h)
  gdb procps)
CBINDGEN_VERSION=0.29

missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  section "apt-get install ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" > /dev/null
fi
if ! cbindgen --version 2>/dev/null | grep -q "cbindgen ${CBINDGEN_VERSION}\."; then
  section "cargo install cbindgen ${CBINDGEN_VERSION}"
  cargo install cbindgen --version "~${CBINDGEN_VERSION}" --locked --quiet
fi
export PATH="$HOME/.cargo/bin:$PATH"

section "cargo fmt --check"
cargo fmt --all -- --check
section "cargo clippy -D warnings"
cargo clippy --workspace --all-targets --locked -- -D warnings
section "rustdoc -D warnings"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked --quiet
section "cargo test"
# (The examples are built by clippy above; the tests need not build them again.)
cargo test --workspace --locked --lib --bins --tests
cargo test --workspace --locked --doc

section "include/fdcc/fdcc.h is what cbindgen generates"
fresh=$(mktemp)
trap 'rm -f "$fresh"' EXIT
cbindgen --config cbindgen.toml --output "$fresh" rust/fdcc-capi 2> /dev/null
diff -u include/fdcc/fdcc.h "$fresh"

section "CMake: C/C++ tests, examples, install, valgrind, ROS (rostest)"
# catkin's CMake (pulled in by the ROS packages) needs Debian's Python, not pyenv's.
ROS_PYTHON=(-DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3)
cmake -S . -B build/ci -G Ninja -DCMAKE_BUILD_TYPE=Release -DFDCC_VALGRIND=ON -DFDCC_BUILD_ROS=ON "${ROS_PYTHON[@]}" > /dev/null
cmake --build build/ci
# Two at a time; the rostests one at a time among them (RESOURCE_LOCK).
ctest --test-dir build/ci --output-on-failure -j2

section "Python: the wheel, its tests (C ABI identity, MuJoCo), the README's example"
bash tests/python/run.sh build/ci

section "ABI: libfdcc against the baseline in abi/ (libabigail)"
bash tests/abi/check.sh build/ci

section "Debian packages: build, lintian, install, use without cargo, remove"
bash tests/packages/run.sh

section "fuzzing the C ABI (bounded: ${FDCC_FUZZ_SECONDS:-20} s per target)"
bash tests/fuzz/run.sh

section "CMake: C/C++ tests under ASan + UBSan"
# (The ROS plugins are loaded by uninstrumented ROS processes: not here.)
cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFDCC_SANITIZE=ON -DFDCC_BUILD_ROS=OFF > /dev/null
cmake --build build/sanitize
ctest --test-dir build/sanitize --output-on-failure
section "all passed"
