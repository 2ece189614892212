// Links against an installed fdcc and checks the ABI at run time.
#include <fdcc/fdcc.hpp>

#include <cstdio>

int main() {
  const fdcc::Params p = fdcc::default_params();
  std::printf("fdcc %s abi %u, default stiffness %.0f N/m\n", fdcc::version().c_str(), fdcc_abi_version(),
              p.stiffness[0]);
  return fdcc_abi_version() == FDCC_ABI_VERSION && p.stiffness[0] == 500.0 ? 0 : 1;
}
