// cartesian_controller.h: the ros_control controllers, one template over the
// hardware interface (position or velocity) and the behaviour (compliance,
// motion, force). Everything but moving data between the joint handles and
// the engine lives in ComplianceCore, shared with the nodelet.
#pragma once

#include <controller_interface/controller.h>
#include <hardware_interface/joint_command_interface.h>
#include <ros/console.h>

#include <type_traits>
#include <vector>

#include "fdcc_controllers/compliance_core.h"

namespace fdcc_controllers {

template <class Interface, Mode M>
class CartesianController : public controller_interface::Controller<Interface> {
  static constexpr bool kPosition = std::is_same<Interface, hardware_interface::PositionJointInterface>::value;

 public:
  bool init(Interface* hw, ros::NodeHandle& nh) override {
    try {
      core_.init(nh, M);
      handles_.clear();
      for (const std::string& joint : core_.config().joints) handles_.push_back(hw->getHandle(joint));
    } catch (const ConfigError& e) {
      ROS_ERROR("%s: %s", nh.getNamespace().c_str(), e.what());
      return false;
    } catch (const hardware_interface::HardwareInterfaceException& e) {
      ROS_ERROR("%s: parameter 'joints': %s", nh.getNamespace().c_str(), e.what());
      return false;
    } catch (const std::exception& e) {
      ROS_ERROR("%s: %s", nh.getNamespace().c_str(), e.what());
      return false;
    }
    q_.assign(handles_.size(), 0.0);
    q_cmd_.assign(handles_.size(), 0.0);
    qd_cmd_.assign(handles_.size(), 0.0);
    ROS_INFO("%s: FDCC %s controller on %zu joints, %s interface, base '%s', end effector '%s'",
             nh.getNamespace().c_str(), mode_name(M), handles_.size(), kPosition ? "position" : "velocity",
             core_.config().robot_base_link.c_str(), core_.config().end_effector_link.c_str());
    return true;
  }

  void starting(const ros::Time& /*time*/) override {
    read_positions();
    core_.start(q_.data());
    // A measured joint that cannot be true: no command yet, so none is
    // written and the hardware holds; update() starts once they are sane.
    if (!core_.has_command()) return;
    core_.hold(q_cmd_.data(), qd_cmd_.data());
    write(/*still=*/true);
  }

  void update(const ros::Time& time, const ros::Duration& period) override {
    read_positions();
    // On failure the core has written the last good command: hold it.
    core_.update(time, q_.data(), period.toSec(), q_cmd_.data(), qd_cmd_.data());
    if (core_.has_command()) write(/*still=*/false);
  }

  void stopping(const ros::Time& /*time*/) override {
    // Leave the robot still where it is.
    read_positions();
    q_cmd_ = q_;
    write(/*still=*/true);
  }

 private:
  void read_positions() noexcept {
    for (std::size_t k = 0; k < handles_.size(); ++k) q_[k] = handles_[k].getPosition();
  }

  void write(bool still) noexcept {
    for (std::size_t k = 0; k < handles_.size(); ++k) {
      if (kPosition) {
        handles_[k].setCommand(q_cmd_[k]);
      } else {
        handles_[k].setCommand(still ? 0.0 : qd_cmd_[k]);
      }
    }
  }

  ComplianceCore core_;
  std::vector<hardware_interface::JointHandle> handles_;
  std::vector<double> q_, q_cmd_, qd_cmd_;
};

}  // namespace fdcc_controllers
