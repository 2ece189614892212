#!/usr/bin/env bash
# The ABI check (libabigail): the freshly built libfdcc against the baseline
# committed in abi/, and proof that the check fails on an incompatible change
# and passes an added function.
#
#   bash tests/abi/check.sh <build dir>            check (tests/run.sh does)
#   bash tests/abi/check.sh <build dir> --update   regenerate the baseline
#
# Two descriptions make the baseline:
#  * abi/libfdcc.abi.xml, abidw of the shared library: its SONAME, the
#    libraries it needs, and every exported symbol with its version node
#    (FDCC_<ABI>). A removed or renamed function, or another SONAME, fails.
#  * abi/fdcc-header.abi.xml, abidw of a probe built from include/fdcc/fdcc.h
#    (a pointer to every function the header declares): the signatures and
#    the layouts of the structs (fdcc_params, fdcc_pose, ...). libabigail does
#    not read Rust's debug information, but the header is generated from the
#    Rust code (and checked to be), so its C types are the ABI. A changed
#    signature, a field added, removed or moved, fails.
# Added functions pass (abidiff --no-added-syms). An incompatible change is
# made deliberately by bumping FDCC_ABI_VERSION (rust/fdcc-capi/src/lib.rs:
# the SONAME and the version node follow), regenerating the header, and
# running this script with --update.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
mode=${2:-check}
# shellcheck source=tests/abi/header.sh
source "$repo/tests/abi/header.sh"
abi=$(header_abi_version "$repo/include/fdcc/fdcc.h")
lib="$build/libfdcc.so.$abi"
[ -f "$lib" ] || { echo "abi: $lib not found (FDCC_ABI_VERSION $abi)"; exit 1; }
work="$build/abi"
rm -rf "$work"
mkdir -p "$work"

dump() { abidw --no-corpus-path --no-comp-dir-path --no-show-locs --out-file "$2" "$1"; }

# probe <include dir> <name>: a shared object holding a pointer to every
# function declared in <include dir>/fdcc/fdcc.h, with debug information.
probe() {
  local inc=$1 name=$2
  {
    echo '#include <fdcc/fdcc.h>'
    header_functions "$inc/fdcc/fdcc.h" |
      sed 's/.*/__typeof__(&) *const fdcc_probe_& = \&&;/'
  } > "$work/$name.c"
  cc -g -O0 -fPIC -shared -I"$inc" "$work/$name.c" -o "$work/$name.so"
  dump "$work/$name.so" "$work/$name.xml"
}

# The library's own debug information is Rust's, which libabigail does not
# read: its symbols are what count, from a stripped copy (no build paths).
objcopy --strip-debug "$lib" "$work/libfdcc.so.$abi"
dump "$work/libfdcc.so.$abi" "$work/libfdcc.xml"
probe "$repo/include" header
if [ "$mode" = --update ]; then
  cp "$work/libfdcc.xml" "$repo/abi/libfdcc.abi.xml"
  cp "$work/header.xml" "$repo/abi/fdcc-header.abi.xml"
  echo "abi: baseline regenerated for libfdcc.so.$abi"
  exit 0
fi

# compare <baseline> <current> <what>: 0 when nothing but additions changed.
compare() {
  local rc=0
  abidiff --no-added-syms "$1" "$2" > "$work/$3.diff" 2>&1 || rc=$?
  return $rc
}
status=0
for pair in "libfdcc.abi.xml libfdcc.xml library" "fdcc-header.abi.xml header.xml header"; do
  set -- $pair
  if compare "$repo/abi/$1" "$work/$2" "$3"; then
    echo "abi: $3 compatible with the baseline"
  else
    echo "abi: $3 is not compatible with the baseline abi/$1:"
    cat "$work/$3.diff"
    status=1
  fi
done
[ $status -eq 0 ] || {
  echo "abi: an incompatible change needs FDCC_ABI_VERSION bumped and the baseline regenerated (see this script)"
  exit 1
}

# Proof that the check works: variants of the Rust sources, through cbindgen
# to a header, through the probe to abidiff.
variant() {  # variant <name> <sed script> <file>
  local dir="$work/$1"
  mkdir -p "$dir/src"
  cp -r "$repo/rust" "$repo/Cargo.toml" "$repo/Cargo.lock" "$repo/cbindgen.toml" "$dir/src/"
  sed -i "$2" "$dir/src/$3"
  mkdir -p "$dir/include/fdcc"
  (cd "$dir/src" && cbindgen --config cbindgen.toml --output "$dir/include/fdcc/fdcc.h" rust/fdcc-capi 2> /dev/null)
  probe "$dir/include" "$1"
}
variant inserted '/^pub struct fdcc_params {/,/^}/ s/^    pub link_mass: f64,$/&\n    pub inserted_by_the_abi_check: f64,/' \
  rust/fdcc-capi/src/types.rs
grep -q inserted_by_the_abi_check "$work/inserted/include/fdcc/fdcc.h" || { echo "abi: the variant was not made"; exit 1; }
if compare "$repo/abi/fdcc-header.abi.xml" "$work/inserted.xml" inserted; then
  echo "abi: a field inserted in fdcc_params was NOT caught"
  exit 1
fi
grep -q "fdcc_params" "$work/inserted.diff" || { cat "$work/inserted.diff"; echo "abi: the report does not name fdcc_params"; exit 1; }
echo "abi: a field inserted in the middle of fdcc_params is caught ($(grep -c 'size changed' "$work/inserted.diff") size changes reported)"
variant added '$ a /// Added by the ABI check.\n#[unsafe(no_mangle)]\npub extern "C" fn fdcc_added_by_the_abi_check() -> u32 {\n    1\n}' \
  rust/fdcc-capi/src/lib.rs
grep -q fdcc_added_by_the_abi_check "$work/added.c" || { echo "abi: the added function did not reach the header"; exit 1; }
if compare "$repo/abi/fdcc-header.abi.xml" "$work/added.xml" added; then
  echo "abi: an added function passes"
else
  cat "$work/added.diff"
  echo "abi: an added function was rejected"
  exit 1
fi
echo "abi: ok"
