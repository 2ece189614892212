// Stand-in for ros_control's hardware_interface/internal/interface_manager.h
// (tests only). Interfaces are looked up by their demangled type name; the
// stand-in does not combine interfaces of nested interface managers.
#pragma once

#include <hardware_interface/internal/demangle_symbol.h>

#include <map>
#include <string>
#include <vector>

namespace hardware_interface {

class InterfaceManager {
 public:
  template <class T>
  void registerInterface(T* iface) {
    interfaces_[internal::demangledTypeName<T>()] = iface;
  }

  void registerInterfaceManager(InterfaceManager* iface_man) { interface_managers_.push_back(iface_man); }

  /// The registered interface of type T, or nullptr.
  template <class T>
  T* get() {
    auto found = interfaces_.find(internal::demangledTypeName<T>());
    if (found != interfaces_.end()) return static_cast<T*>(found->second);
    for (InterfaceManager* manager : interface_managers_) {
      if (T* iface = manager->get<T>()) return iface;
    }
    return nullptr;
  }

  std::vector<std::string> getNames() const {
    std::vector<std::string> names;
    for (const auto& entry : interfaces_) names.push_back(entry.first);
    return names;
  }

 protected:
  typedef std::map<std::string, void*> InterfaceMap;
  InterfaceMap interfaces_;
  std::vector<InterfaceManager*> interface_managers_;
};

}  // namespace hardware_interface
