#!/usr/bin/env bash
# The Debian packages as a plant PC gets them: build libfdcc<ABI> and
# libfdcc-dev (packaging/build-debs.sh, lintian included), install them on
# this machine, and then, with no cargo on PATH, build and run the C and C++
# examples against them through find_package(fdcc) and through pkg-config,
# and build the catkin package fdcc_controllers against them (its CMake must
# find fdcc and not build it) and load its nodelet through pluginlib in a
# real nodelet manager. Removing the packages must leave no file behind.
# Needs root (or sudo) for dpkg. Usage: bash tests/packages/run.sh
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
cd "$repo"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
build="$repo/build/deb"
work="$repo/build/packages"
rm -rf "$work"
mkdir -p "$work"

bash packaging/build-debs.sh "$build"
debs=("$build"/libfdcc*.deb)
packages=()
for d in "${debs[@]}"; do packages+=("$(dpkg-deb -f "$d" Package)"); done
echo "packages: ${packages[*]}"

remove() { $SUDO dpkg --purge "${packages[@]}" > /dev/null 2>&1 || true; }
trap remove EXIT
$SUDO dpkg -i "${debs[@]}" > "$work/dpkg.log"
for p in "${packages[@]}"; do dpkg-query -L "$p"; done | sort -u > "$work/files"
files=$(while read -r f; do [ -d "$f" ] || echo "$f"; done < "$work/files")
echo "packages: installed ($(echo "$files" | wc -l) files)"

# No cargo from here on.
PATH=$(echo "$PATH" | tr ':' '\n' | grep -v '\.cargo' | paste -sd: -)
export PATH
if command -v cargo > /dev/null; then echo "packages: cargo is still on PATH"; exit 1; fi

# The examples through find_package(fdcc): the C one on the shared library,
# the C++ one on the static library.
mkdir -p "$work/cmake"
cat > "$work/cmake/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.16)
project(uses_fdcc C CXX)
find_package(fdcc 0.1 REQUIRED)
add_executable(demo_c "$repo/examples/compliance_demo.c")
target_link_libraries(demo_c PRIVATE fdcc::fdcc m)
add_executable(demo_cpp "$repo/examples/compliance_demo.cpp")
set_target_properties(demo_cpp PROPERTIES CXX_STANDARD 17)
target_link_libraries(demo_cpp PRIVATE fdcc::fdcc_static)
CMAKE
cmake -S "$work/cmake" -B "$work/cmake/build" -G Ninja > "$work/cmake.log"
cmake --build "$work/cmake/build" > "$work/cmake-build.log"
ldd "$work/cmake/build/demo_c" | grep -qE "libfdcc.so.[0-9]+ => (/usr)?/lib/[^ ]*/libfdcc.so" ||
  { ldd "$work/cmake/build/demo_c"; echo "packages: demo_c does not use the installed libfdcc"; exit 1; }
"$work/cmake/build/demo_c" robots/ur10.urdf > "$work/demo_c.out"
"$work/cmake/build/demo_cpp" robots/kr16.urdf > "$work/demo_cpp.out"
echo "packages: the examples build with find_package(fdcc) and run"

# The same through pkg-config.
cc -std=c99 "$repo/examples/compliance_demo.c" $(pkg-config --cflags --libs fdcc) -lm -o "$work/demo_pc"
"$work/demo_pc" robots/ur10.urdf > "$work/demo_pc.out"
cc -std=c99 "$repo/examples/compliance_demo.c" $(pkg-config --cflags fdcc) \
  -Wl,-Bstatic $(pkg-config --libs-only-l fdcc) -Wl,-Bdynamic $(pkg-config --static --libs-only-l fdcc | sed 's/-lfdcc//') \
  -lm -o "$work/demo_pc_static"
"$work/demo_pc_static" robots/ur10.urdf > /dev/null
c++ -std=c++17 "$repo/examples/compliance_demo.cpp" $(pkg-config --cflags --libs fdcc) -o "$work/demo_pc_cpp"
"$work/demo_pc_cpp" robots/kr16.urdf > /dev/null
echo "packages: the C and C++ examples build with pkg-config (shared and static) and run"

# The catkin package against the installed library.
bash tests/ros/catkin_workspace.sh "$repo" "$work/catkin" "" "$repo/tests/packages/fdcc_plugin_probe"
grep -q "fdcc_controllers: libfdcc from the installed fdcc" "$work/catkin/catkin_make.log" ||
  { echo "packages: the catkin build did not use the installed fdcc"; exit 1; }
grep -q "plugins: 6 of 6 loaded" "$work/catkin/plugins.log" || { echo "packages: the controller plugins did not load"; exit 1; }
echo "packages: fdcc_controllers builds against the installed library; its nodelet and its six controllers load through pluginlib"

trap - EXIT
remove
left=$(echo "$files" | while read -r f; do [ -e "$f" ] || [ -L "$f" ] && echo "$f"; done || true)
[ -z "$left" ] || { echo "packages: files left after removal:"; echo "$left"; exit 1; }
echo "packages: removed, no file left behind"
