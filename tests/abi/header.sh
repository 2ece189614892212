# Shared by tests/abi/*.sh (sourced): what include/fdcc/fdcc.h declares.

# The FDCC_ABI_VERSION of header $1.
header_abi_version() { sed -n 's/^#define FDCC_ABI_VERSION \([0-9]*\)$/\1/p' "$1"; }

# The fdcc_* functions header $1 declares, one a line, sorted.
header_functions() { grep -oE '\bfdcc_[a-z0-9_]+\(' "$1" | tr -d '(' | sort -u; }
