#!/usr/bin/env bash
# Installs the build tree $1 into a scratch prefix, then builds and runs an
# outside project against it with find_package(fdcc) and with pkg-config.
set -euo pipefail
build=$1
src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" > /dev/null
cmake -S "$src/tests/consumer" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" > /dev/null
cmake --build "$scratch/build" > /dev/null
LD_LIBRARY_PATH="$scratch/prefix/lib" "$scratch/build/consumer_shared"
"$scratch/build/consumer_static"
echo "consumer: cmake ok"
export PKG_CONFIG_PATH="$scratch/prefix/lib/pkgconfig"
c++ -std=c++17 "$src/tests/consumer/main.cpp" -o "$scratch/pc_consumer" $(pkg-config --cflags fdcc) \
  "$scratch/prefix/lib/libfdcc.a" $(pkg-config --static --libs-only-l fdcc | sed 's/-lfdcc//')
"$scratch/pc_consumer"
c++ -std=c++17 "$src/tests/consumer/main.cpp" -o "$scratch/pc_consumer_shared" $(pkg-config --cflags --libs fdcc)
LD_LIBRARY_PATH="$scratch/prefix/lib" "$scratch/pc_consumer_shared"
echo "consumer: pkg-config ok"
