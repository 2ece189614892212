// Stand-in for ros_control's hardware_interface/robot_hw.h (tests only).
#pragma once

#include <hardware_interface/controller_info.h>
#include <hardware_interface/hardware_interface.h>
#include <hardware_interface/internal/interface_manager.h>
#include <ros/duration.h>
#include <ros/node_handle.h>
#include <ros/time.h>

#include <list>
#include <memory>

namespace hardware_interface {

/// A robot: the interfaces it registered plus the read/write hooks a
/// control loop calls around the controllers' update.
class RobotHW : public InterfaceManager {
 public:
  virtual ~RobotHW() = default;
  virtual bool init(ros::NodeHandle& /*root_nh*/, ros::NodeHandle& /*robot_hw_nh*/) { return true; }
  virtual bool prepareSwitch(const std::list<ControllerInfo>& /*start_list*/,
                             const std::list<ControllerInfo>& /*stop_list*/) {
    return true;
  }
  virtual void doSwitch(const std::list<ControllerInfo>& /*start_list*/,
                        const std::list<ControllerInfo>& /*stop_list*/) {}
  virtual void read(const ros::Time& /*time*/, const ros::Duration& /*period*/) {}
  virtual void write(const ros::Time& /*time*/, const ros::Duration& /*period*/) {}
};

typedef std::shared_ptr<RobotHW> RobotHWSharedPtr;

}  // namespace hardware_interface
