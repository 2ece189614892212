// cartesian_controller.h: the ros_control controllers, one template over the
// hardware interface (position or velocity) and the behaviour (compliance,
// motion, force). Everything but moving data between the hardware's handles
// and the engine lives in ComplianceCore, shared with the nodelet.
#pragma once

#include <controller_interface/multi_interface_controller.h>
#include <hardware_interface/force_torque_sensor_interface.h>
#include <hardware_interface/joint_command_interface.h>
#include <ros/console.h>

#include <algorithm>
#include <string>
#include <type_traits>
#include <vector>

#include "fdcc_controllers/compliance_core.h"

namespace fdcc_controllers {

/// The joints through Interface (required) and, with ft_sensor_handle set,
/// the force-torque sensor through the hardware's
/// ForceTorqueSensorInterface, read in the same cycle as the joints.
template <class Interface, Mode M>
class CartesianController
    : public controller_interface::MultiInterfaceController<Interface, hardware_interface::ForceTorqueSensorInterface> {
  static constexpr bool kPosition = std::is_same<Interface, hardware_interface::PositionJointInterface>::value;
  using Base =
      controller_interface::MultiInterfaceController<Interface, hardware_interface::ForceTorqueSensorInterface>;

 public:
  /// The sensor interface is optional: a cell without one runs on the
  /// ft_sensor_wrench topic.
  CartesianController() : Base(/*allow_optional_interfaces=*/true) {}

  bool init(hardware_interface::RobotHW* robot_hw, ros::NodeHandle& nh) override {
    Interface* hw = robot_hw->get<Interface>();
    if (hw == nullptr) {
      ROS_ERROR("%s: this controller needs a hardware interface of type '%s', which the robot does not expose",
                nh.getNamespace().c_str(), hardware_interface::internal::demangledTypeName<Interface>().c_str());
      return false;
    }
    auto* sensors = robot_hw->get<hardware_interface::ForceTorqueSensorInterface>();
    const ComplianceCore::SensorLookup lookup = [&](const std::string& name) {
      if (sensors == nullptr) {
        throw ConfigError("ft_sensor_handle", "'" + name +
                                                  "': the robot exposes no hardware_interface::"
                                                  "ForceTorqueSensorInterface (unset it to read the "
                                                  "ft_sensor_wrench topic)");
      }
      try {
        sensor_ = sensors->getHandle(name);
      } catch (const hardware_interface::HardwareInterfaceException&) {
        std::string names;
        for (const std::string& n : sensors->getNames()) names += (names.empty() ? "'" : ", '") + n + "'";
        throw ConfigError("ft_sensor_handle", "'" + name + "' is not a sensor of the robot (it has " +
                                                  (names.empty() ? std::string("none") : names) + ")");
      }
      return sensor_.getFrameId();
    };
    try {
      core_.init(nh, FDCC_SCOPE_CONTROLLER, M, lookup);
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
    const std::string sensor = !core_.sensor_from_hardware()
                                   ? std::string(M == Mode::kMotion ? "no sensor" : "sensor on ft_sensor_wrench")
                                   : "sensor handle '" + sensor_.getName() + "' in '" +
                                         core_.config().ft_sensor_ref_link + "'";
    ROS_INFO("%s: FDCC %s controller on %zu joints, %s interface, base '%s', end effector '%s', %s",
             nh.getNamespace().c_str(), mode_name(M), handles_.size(), kPosition ? "position" : "velocity",
             core_.config().robot_base_link.c_str(), core_.config().end_effector_link.c_str(), sensor.c_str());
    return true;
  }

 protected:
  /// As the base, but a sensor interface the controller does not read is
  /// not reported as claimed: without ft_sensor_handle the claims are the
  /// joints' interface alone.
  bool initRequest(hardware_interface::RobotHW* robot_hw, ros::NodeHandle& root_nh, ros::NodeHandle& controller_nh,
                   typename Base::ClaimedResources& claimed_resources) override {
    if (!Base::initRequest(robot_hw, root_nh, controller_nh, claimed_resources)) return false;
    if (!core_.sensor_from_hardware()) {
      const std::string sensor_type =
          hardware_interface::internal::demangledTypeName<hardware_interface::ForceTorqueSensorInterface>();
      claimed_resources.erase(std::remove_if(claimed_resources.begin(), claimed_resources.end(),
                                             [&](const hardware_interface::InterfaceResources& r) {
                                               return r.hardware_interface == sensor_type;
                                             }),
                              claimed_resources.end());
    }
    return true;
  }

 public:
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
    if (core_.sensor_from_hardware()) core_.read_sensor(time, sensor_.getForce(), sensor_.getTorque());
    // On failure the core has written the last good command: hold it.
    core_.update(time, q_.data(), period.toSec(), q_cmd_.data(), qd_cmd_.data());
    if (core_.has_command()) write(/*still=*/false);
  }

  void stopping(const ros::Time& /*time*/) override {
    // Leave the robot still where it is.
    core_.stop();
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
  hardware_interface::ForceTorqueSensorHandle sensor_;
  std::vector<double> q_, q_cmd_, qd_cmd_;
};

}  // namespace fdcc_controllers
