// Stand-in for ros_control's hardware_interface/joint_command_interface.h (tests only).
#pragma once

#include <hardware_interface/internal/hardware_resource_manager.h>
#include <hardware_interface/joint_state_interface.h>

#include <cassert>
#include <string>

namespace hardware_interface {

/// A joint state handle that can also write one command.
class JointHandle : public JointStateHandle {
 public:
  JointHandle() = default;
  JointHandle(const JointStateHandle& js, double* cmd) : JointStateHandle(js), cmd_(cmd) {
    if (cmd_ == nullptr) {
      throw HardwareInterfaceException("Cannot create handle '" + js.getName() + "'. Command data pointer is null.");
    }
  }
  void setCommand(double command) {
    assert(cmd_);
    *cmd_ = command;
  }
  double getCommand() const {
    assert(cmd_);
    return *cmd_;
  }
  const double* getCommandPtr() const {
    assert(cmd_);
    return cmd_;
  }

 private:
  double* cmd_ = nullptr;
};

class JointCommandInterface : public HardwareResourceManager<JointHandle, ClaimResources> {};
class EffortJointInterface : public JointCommandInterface {};
class VelocityJointInterface : public JointCommandInterface {};
class PositionJointInterface : public JointCommandInterface {};

}  // namespace hardware_interface
