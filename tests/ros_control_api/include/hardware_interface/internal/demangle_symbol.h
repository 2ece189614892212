// Stand-in for ros_control's hardware_interface/internal/demangle_symbol.h (tests only).
#pragma once

#include <cxxabi.h>

#include <cstdlib>
#include <string>
#include <typeinfo>

namespace hardware_interface {
namespace internal {

/// The readable C++ name of a mangled type name (the input if that fails).
inline std::string demangleSymbol(const char* name) {
  int status = 0;
  char* readable = abi::__cxa_demangle(name, nullptr, nullptr, &status);
  if (readable == nullptr) return name;
  std::string out(readable);
  std::free(readable);
  return out;
}

template <class T>
inline std::string demangledTypeName() {
  return demangleSymbol(typeid(T).name());
}

template <class T>
inline std::string demangledTypeName(const T& val) {
  return demangleSymbol(typeid(val).name());
}

}  // namespace internal
}  // namespace hardware_interface
