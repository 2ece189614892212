// sim_robot_hw.h: a simulated position/velocity-controlled arm as a RobotHW,
// what a ros_control hardware driver registers. Each joint follows its
// position command with a first-order servo lag (time constant tau), or
// integrates its velocity command. A force-torque sensor handle ("wrench"
// in sensor_link unless told otherwise) reads force and torque, as a driver
// with a wrist sensor exposes it.
#pragma once

#include <hardware_interface/force_torque_sensor_interface.h>
#include <hardware_interface/joint_command_interface.h>
#include <hardware_interface/joint_state_interface.h>
#include <hardware_interface/robot_hw.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

class SimRobotHW : public hardware_interface::RobotHW {
 public:
  SimRobotHW(const std::vector<std::string>& joints, const std::vector<double>& q0, double tau = 0.01,
             const std::string& sensor_frame = "sensor_link", bool with_sensor = true,
             const std::string& sensor_handle = "wrench")
      : q(q0), qd(q0.size(), 0.0), effort(q0.size(), 0.0), position_cmd(q0), velocity_cmd(q0.size(), 0.0), tau_(tau) {
    for (std::size_t i = 0; i < joints.size(); ++i) {
      hardware_interface::JointStateHandle state(joints[i], &q[i], &qd[i], &effort[i]);
      state_interface_.registerHandle(state);
      position_interface_.registerHandle(hardware_interface::JointHandle(state, &position_cmd[i]));
      velocity_interface_.registerHandle(hardware_interface::JointHandle(state, &velocity_cmd[i]));
    }
    registerInterface(&state_interface_);
    registerInterface(&position_interface_);
    registerInterface(&velocity_interface_);
    if (!with_sensor) return;
    sensor_interface_.registerHandle(
        hardware_interface::ForceTorqueSensorHandle(sensor_handle, sensor_frame, force.data(), torque.data()));
    registerInterface(&sensor_interface_);
  }

  /// Advances the joints by dt under the position or the velocity commands.
  void step(double dt, bool velocity_mode) {
    const double alpha = 1.0 - std::exp(-dt / tau_);
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double before = q[i];
      q[i] = velocity_mode ? q[i] + dt * velocity_cmd[i] : q[i] + alpha * (position_cmd[i] - q[i]);
      qd[i] = (q[i] - before) / dt;
    }
  }

  std::vector<double> q, qd, effort, position_cmd, velocity_cmd;
  std::array<double, 3> force{}, torque{};  ///< the sensor's reading, in its frame

 private:
  double tau_;
  hardware_interface::JointStateInterface state_interface_;
  hardware_interface::PositionJointInterface position_interface_;
  hardware_interface::VelocityJointInterface velocity_interface_;
  hardware_interface::ForceTorqueSensorInterface sensor_interface_;
};
