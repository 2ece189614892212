// Stand-in for ros_control's hardware_interface/controller_info.h (tests only).
#pragma once

#include <hardware_interface/interface_resources.h>

#include <string>
#include <vector>

namespace hardware_interface {

struct ControllerInfo {
  std::string name;
  std::string type;
  std::vector<InterfaceResources> claimed_resources;
};

}  // namespace hardware_interface
