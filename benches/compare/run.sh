#!/usr/bin/env bash
# Builds and runs the side-by-side benchmark: ns per step (noisy; ratios are
# taken within one run) and instructions per step under callgrind
# (repeatable). Usage: bash benches/compare/run.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/bench}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" --target compare_bench > /dev/null
exe="$build/benches/compare/compare_bench"
urdf=robots/ur10.urdf
"$exe" "$urdf"
count() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$exe" "$urdf" count "$1" "$2" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
echo "instructions per internal step (callgrind, (I(16000) - I(8000)) / 8000):"
for which in kdl fdcc; do
  a=$(count "$which" 8000)
  b=$(count "$which" 16000)
  echo "  $which: $(( (b - a) / 8000 ))"
done
