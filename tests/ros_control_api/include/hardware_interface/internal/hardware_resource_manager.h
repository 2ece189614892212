// Stand-in for ros_control's hardware_interface/internal/hardware_resource_manager.h (tests only).
#pragma once

#include <hardware_interface/hardware_interface.h>
#include <hardware_interface/internal/resource_manager.h>

#include <stdexcept>
#include <string>

namespace hardware_interface {

struct ClaimResources {
  static void claim(HardwareInterface* hw, const std::string& name) { hw->claim(name); }
};

struct DontClaimResources {
  static void claim(HardwareInterface* /*hw*/, const std::string& /*name*/) {}
};

/// A hardware interface holding handles; getHandle claims the resource when
/// the policy says so and throws HardwareInterfaceException for unknown names.
template <class ResourceHandle, class ClaimPolicy = DontClaimResources>
class HardwareResourceManager : public HardwareInterface, public ResourceManager<ResourceHandle> {
 public:
  typedef ResourceHandle ResourceHandleType;

  ResourceHandle getHandle(const std::string& name) {
    try {
      ResourceHandle handle = this->ResourceManager<ResourceHandle>::getHandle(name);
      ClaimPolicy::claim(this, name);
      return handle;
    } catch (const std::logic_error& e) {
      throw HardwareInterfaceException(e.what());
    }
  }
};

}  // namespace hardware_interface
