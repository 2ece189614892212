#!/usr/bin/env bash
# The side-by-side benchmark (not a test): one FDCC internal step through
# Rust and through the C ABI, the FZI-style KDL step and Pinocchio's best
# step, on the UR10, a 7-DoF arm and synthetic 12-, 24- and 48-joint chains:
# ns per step (median of 21 runs; noisy, so the ratios are taken within this
# one run), instructions per step under callgrind (repeatable), and the
# latency distribution of 1,000,000 updates.
#
#   bash benches/compare/run.sh [build-dir]
#
# Pinocchio comes from the PyPI wheel `pin` (libpinocchio with headers and
# CMake files), installed once into a virtual environment outside the
# repository ($FDCC_PIN_VENV, default ~/.cache/fdcc/venv-pin). Set
# FDCC_BENCH_NO_PINOCCHIO=1 to skip it.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/bench}
venv=${FDCC_PIN_VENV:-$HOME/.cache/fdcc/venv-pin}
prefix_args=()
if [ -z "${FDCC_BENCH_NO_PINOCCHIO:-}" ]; then
  if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import pinocchio" 2> /dev/null; then
    echo "== installing Pinocchio (pip install pin==4.1.0) into $venv"
    /usr/bin/python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet pin==4.1.0
  fi
  prefix=$("$venv/bin/python" -c "import cmeel, sys; print(cmeel.__path__[0] + '.prefix')" 2> /dev/null ||
    echo "$venv/lib/python3.11/site-packages/cmeel.prefix")
  prefix_args=(-DCMAKE_PREFIX_PATH="$prefix")
fi
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFDCC_BUILD_ROS=OFF "${prefix_args[@]}" > /dev/null 2>&1
cmake --build "$build" --target compare_bench > /dev/null
exe="$build/benches/compare/compare_bench"
pin="$build/benches/compare/pinocchio_bench"
if [ ${#prefix_args[@]} -gt 0 ]; then
  cmake --build "$build" --target pinocchio_bench > /dev/null
fi
[ -x "$pin" ] || pin=""
cargo build --release --quiet -p fdcc --example bench_chain
rust=target/release/examples/bench_chain
urdfs="$build/urdfs"
mkdir -p "$urdfs"
"$exe" urdfs "$urdfs"
cp robots/ur10.urdf "$urdfs/ur10.urdf"
cp tests/urdf/arm7.urdf "$urdfs/arm7.urdf"

count() {  # count WHICH URDF N -> instructions per step
  local which=$1 urdf=$2 n=$3 out
  if [ "$which" = pinocchio ]; then
    out=$(valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file=/dev/null "$pin" count "$urdf" "$n" 2>&1)
  else
    out=$(valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file=/dev/null "$exe" count "$which" "$urdf" "$n" 2>&1)
  fi
  echo "$out" | sed -n 's/.*Collected : \([0-9]*\).*/\1/p' | awk -v n="$n" '{printf "%.0f", $1 / n}'
}
field() { sed -n "s/^time $1 //p"; }

echo "date: $(date -u +%Y-%m-%d), machine: $(nproc) cores, $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
printf "\n%-8s %4s | %9s %9s %9s %9s | %8s %8s %8s | %9s %9s | %9s %9s\n" chain dof "Rust ns" "C ABI ns" "KDL ns" "Pin ns" \
  "fdcc Ir" "KDL Ir" "Pin Ir" "KDL/fdcc" "Pin/fdcc" "KDL/fdcc" "Pin/fdcc"
printf "%-8s %4s | %39s | %26s | %19s | %19s\n" "" "" "ns per step (median of 21 runs)" "instructions per step" "time ratio" "instruction ratio"
for chain in ur10 arm7 chain12 chain24 chain48; do
  urdf="$urdfs/$chain.urdf"
  dof=$(grep -c 'type="revolute"\|type="continuous"\|type="prismatic"' "$urdf")
  times=$("$exe" time "$urdf" 2> /dev/null)
  t_rust=$("$rust" "$urdf" | field rust)
  t_fdcc=$(echo "$times" | field fdcc)
  t_kdl=$(echo "$times" | field kdl)
  t_pin=nan i_pin=nan
  n=2000
  [ "$dof" -gt 12 ] && n=300
  i_fdcc=$(count fdcc "$urdf" "$n")
  i_kdl=$(count kdl "$urdf" "$n")
  if [ -n "$pin" ]; then
    t_pin=$("$pin" time "$urdf" | field pinocchio)
    i_pin=$(count pinocchio "$urdf" "$n")
  fi
  awk -v c="$chain" -v d="$dof" -v tr="$t_rust" -v tf="$t_fdcc" -v tk="$t_kdl" -v tp="$t_pin" \
    -v jf="$i_fdcc" -v jk="$i_kdl" -v jp="$i_pin" 'BEGIN {
      printf "%-8s %4d | %9.0f %9.0f %9.0f %9s | %8d %8d %8s | %9.1f %9s | %9.1f %9s\n", c, d, tr, tf, tk,
        (tp == "nan" ? "-" : sprintf("%.0f", tp)), jf, jk, (jp == "nan" ? "-" : jp), tk / tf,
        (tp == "nan" ? "-" : sprintf("%.2f", tp / tf)), jk / jf, (jp == "nan" ? "-" : sprintf("%.2f", jp / jf)) }'
done
echo
"$exe" latency "$urdfs/ur10.urdf" 1000000
