// hold_position_controller.cpp: the driver's own joint controller in the
// spawner tests (what scaled_pos_joint_traj_controller is on a UR, or
// position_trajectory_controller on kuka_rsi_hw_interface): it claims the
// arm's joints on the position interface and holds them where they were
// when it started. An FDCC controller can only start once a switch stops it.
#include <controller_interface/controller.h>
#include <hardware_interface/joint_command_interface.h>
#include <pluginlib/class_list_macros.hpp>

#include <string>
#include <vector>

namespace fdcc_ros_tests {

class HoldPositionController : public controller_interface::Controller<hardware_interface::PositionJointInterface> {
 public:
  bool init(hardware_interface::PositionJointInterface* hw, ros::NodeHandle& nh) override {
    std::vector<std::string> joints;
    if (!nh.getParam("joints", joints) || joints.empty()) {
      ROS_ERROR("HoldPositionController: no 'joints' in %s", nh.getNamespace().c_str());
      return false;
    }
    for (const std::string& j : joints) handles_.push_back(hw->getHandle(j));
    return true;
  }
  void starting(const ros::Time& /*time*/) override {
    held_.clear();
    for (const auto& h : handles_) held_.push_back(h.getPosition());
  }
  void update(const ros::Time& /*time*/, const ros::Duration& /*period*/) override {
    for (std::size_t i = 0; i < handles_.size(); ++i) handles_[i].setCommand(held_[i]);
  }

 private:
  std::vector<hardware_interface::JointHandle> handles_;
  std::vector<double> held_;
};

}  // namespace fdcc_ros_tests

PLUGINLIB_EXPORT_CLASS(fdcc_ros_tests::HoldPositionController, controller_interface::ControllerBase)
