// Stand-in for ros_control's hardware_interface/interface_resources.h (tests only).
#pragma once

#include <set>
#include <string>

namespace hardware_interface {

/// The resources a controller claimed on one hardware interface type.
struct InterfaceResources {
  InterfaceResources() = default;
  InterfaceResources(const std::string& hw_iface, const std::set<std::string>& res)
      : hardware_interface(hw_iface), resources(res) {}
  std::string hardware_interface;
  std::set<std::string> resources;
};

}  // namespace hardware_interface
