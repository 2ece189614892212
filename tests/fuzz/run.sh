#!/usr/bin/env bash
# Builds the libFuzzer targets against a coverage-instrumented libfdcc.a and
# runs each for a bounded time (default 20 s; FDCC_FUZZ_SECONDS to change).
# A longer run: FDCC_FUZZ_SECONDS=3600 bash tests/fuzz/run.sh
# Needs clang and libclang-rt-14-dev (tests/run.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${FDCC_FUZZ_SECONDS:-20}
out=build/fuzz
mkdir -p "$out"
# Coverage instrumentation of the Rust code for libFuzzer (stable rustc);
# an explicit --target keeps it out of build scripts and proc macros.
host=$(rustc -vV | sed -n 's/^host: //p')
RUSTFLAGS="-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
  -Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
  -Cllvm-args=-sanitizer-coverage-trace-compares -Cdebug-assertions=on" \
  cargo build --release --locked -p fdcc-capi --target-dir target/fuzz --target "$host" --quiet
lib="target/fuzz/$host/release/libfdcc.a"
for target in fuzz_urdf fuzz_abi; do
  clang -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -Iinclude \
    "tests/fuzz/$target.c" "$lib" -lpthread -ldl -lm -o "$out/$target"
done
# Seed corpora: our URDFs (with a two-byte link selector; 0 0 asks for a
# chain from base_link to itself, a panic the fuzzer once found) and a few
# call sequences.
mkdir -p "$out/corpus_urdf" "$out/corpus_abi"
i=0
for f in robots/*.urdf tests/urdf/*.urdf; do
  for sel in '\x00\x01' '\x00\x02' '\x03\x07' '\x08\x09' '\x00\x00'; do
    printf "$sel" | cat - "$f" > "$out/corpus_urdf/seed_$i"
    i=$((i + 1))
  done
done
head -c 4096 /dev/zero > "$out/corpus_abi/zeros"
printf '\x00\x01\x00\x00\x00\x00\x00\x00\xf0\x3f' > "$out/corpus_abi/update"
export FDCC_FUZZ_URDF="$PWD/robots/ur10.urdf"
export ASAN_OPTIONS=detect_leaks=1
for target in fuzz_urdf fuzz_abi; do
  echo "== $target for ${seconds} s"
  "$out/$target" -max_total_time="$seconds" -max_len=65536 -timeout=10 -print_final_stats=1 -artifact_prefix="$out/" \
    "$out/corpus_${target#fuzz_}" 2>&1 | tee "$out/$target.log" | grep -E "^#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|stat::new_units_added|ERROR|panicked|Crash" || true
  grep -q "stat::number_of_executed_units" "$out/$target.log" || { echo "$target did not finish cleanly"; tail -30 "$out/$target.log"; exit 1; }
  if grep -qE "ERROR: (AddressSanitizer|libFuzzer)|SUMMARY: UndefinedBehaviorSanitizer|panicked" "$out/$target.log"; then
    tail -40 "$out/$target.log"; exit 1
  fi
  echo "$target: $(ls "$out/corpus_${target#fuzz_}" | wc -l) corpus files"
done
