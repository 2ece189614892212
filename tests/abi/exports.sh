#!/usr/bin/env bash
# The shared library is a real one: SONAME libfdcc.so.<FDCC_ABI_VERSION>
# with the usual links, nothing exported but the header's fdcc_* functions,
# each in the version node FDCC_<FDCC_ABI_VERSION>; and the static library
# links into a C program that needs nothing beyond the C runtime.
# Usage: exports.sh <build dir> <repo> <C compiler> <libfdcc.a>
set -euo pipefail
build=$1 repo=$2 cc=$3 static=$4
# shellcheck source=tests/abi/header.sh
source "$repo/tests/abi/header.sh"
abi=$(header_abi_version "$repo/include/fdcc/fdcc.h")
fail() { echo "exports: $*"; exit 1; }
so="$build/libfdcc.so.$abi"
[ -f "$so" ] || fail "$so is missing"
[ "$(readlink "$build/libfdcc.so")" = "libfdcc.so.$abi" ] || fail "libfdcc.so does not link to libfdcc.so.$abi"
soname=$(readelf -d "$so" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
[ "$soname" = "libfdcc.so.$abi" ] || fail "SONAME is '$soname', not libfdcc.so.$abi"
# Every defined dynamic symbol: name@@version.
exported=$(readelf --dyn-syms -W "$so" | awk '$1 ~ /^[0-9]+:$/ && $7 != "UND" && $5 != "LOCAL" && NF >= 8 {print $8}' | sort -u)
bad=$(echo "$exported" | grep -vE "^fdcc_[a-z0-9_]+@@FDCC_${abi}\$|^FDCC_${abi}(@@FDCC_${abi})?\$" || true)
[ -z "$bad" ] && echo "exports: only fdcc_* in FDCC_$abi" || fail "exported beyond fdcc_*@@FDCC_$abi:
$bad"
functions=$(echo "$exported" | grep '^fdcc_' | sed 's/@@.*//' | sort)
declared=$(header_functions "$repo/include/fdcc/fdcc.h")
[ "$functions" = "$declared" ] || fail "exported and declared functions differ:
$(diff <(echo "$declared") <(echo "$functions") || true)"
echo "exports: the $(echo "$functions" | wc -l) functions of fdcc.h, nothing else; SONAME $soname"
# The static library in a C program, with the libraries fdcc.pc names.
exe="$build/abi_static_c"
"$cc" -std=c99 -I"$repo/include" "$repo/tests/capi/c99_header.c" "$static" -lpthread -ldl -lm -o "$exe"
needed=$(readelf -d "$exe" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | sort | tr '\n' ' ')
# libgcc_s: the unwinder Rust's panics (caught at the boundary) need; gcc
# links it into every C program that may unwind.
extra=$(readelf -d "$exe" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' |
  grep -vE '^(libc\.so\.6|libm\.so\.6|libpthread\.so\.0|libdl\.so\.2|libgcc_s\.so\.1|ld-linux-x86-64\.so\.2)$' || true)
[ -z "$extra" ] || fail "the static link needs more than the C runtime: $extra"
"$exe" | grep -q "c99 ok" || fail "the statically linked program does not run"
echo "exports: static link needs only $needed"
