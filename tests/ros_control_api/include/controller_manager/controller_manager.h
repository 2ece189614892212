// Stand-in for ros_control's controller_manager/controller_manager.h (tests
// only; see ../../README.md). A driver owns one and calls update() in its
// control loop; the manager offers the services the spawner and rosservice
// use under <nh>/controller_manager/: load_controller, unload_controller,
// switch_controller and list_controllers (controller_manager_msgs).
//
// Behaviour kept from ros_control's documented interface: a controller's
// node handle is <nh>/<name> and its type the parameter <nh>/<name>/type
// (a pluginlib class of controller_interface::ControllerBase); loading
// initialises it and starts nothing; a switch is carried out by the next
// update() (stop, then start) and the service answers once it has been;
// STRICT refuses unknown names, starting a running controller, stopping one
// that is not running, and two running controllers claiming one resource
// (BEST_EFFORT skips the first three); a running controller cannot be
// unloaded.
#pragma once

#include <controller_interface/controller_base.h>
#include <controller_manager_msgs/ListControllers.h>
#include <controller_manager_msgs/LoadController.h>
#include <controller_manager_msgs/SwitchController.h>
#include <controller_manager_msgs/UnloadController.h>
#include <hardware_interface/controller_info.h>
#include <hardware_interface/robot_hw.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>

#include <condition_variable>
#include <list>
#include <mutex>
#include <string>
#include <vector>

namespace controller_manager {

class ControllerManager {
 public:
  explicit ControllerManager(hardware_interface::RobotHW* robot_hw, const ros::NodeHandle& nh = ros::NodeHandle());
  ~ControllerManager();
  ControllerManager(const ControllerManager&) = delete;
  ControllerManager& operator=(const ControllerManager&) = delete;

  /// One control cycle: a pending switch first, then every running
  /// controller's update. `reset_controllers` restarts the running ones.
  void update(const ros::Time& time, const ros::Duration& period, bool reset_controllers = false);

  bool loadController(const std::string& name);
  bool unloadController(const std::string& name);
  /// Waits for update() to carry the switch out (`timeout` s, 0: 5 s).
  bool switchController(const std::vector<std::string>& start_controllers,
                        const std::vector<std::string>& stop_controllers, int strictness, bool start_asap = false,
                        double timeout = 0.0);
  controller_interface::ControllerBase* getControllerByName(const std::string& name);

 private:
  struct Loaded {
    hardware_interface::ControllerInfo info;
    controller_interface::ControllerBaseSharedPtr controller;
  };
  Loaded* find(const std::string& name);
  bool conflicts(const std::list<Loaded*>& start, const std::list<Loaded*>& stop);
  static std::string state_of(const controller_interface::ControllerBase& c);

  bool on_load(controller_manager_msgs::LoadController::Request& req,
               controller_manager_msgs::LoadController::Response& res);
  bool on_unload(controller_manager_msgs::UnloadController::Request& req,
                 controller_manager_msgs::UnloadController::Response& res);
  bool on_switch(controller_manager_msgs::SwitchController::Request& req,
                 controller_manager_msgs::SwitchController::Response& res);
  bool on_list(controller_manager_msgs::ListControllers::Request& req,
               controller_manager_msgs::ListControllers::Response& res);

  hardware_interface::RobotHW* robot_hw_;
  ros::NodeHandle root_nh_, cm_nh_;
  pluginlib::ClassLoader<controller_interface::ControllerBase> loader_;
  // The controllers, shared by the service threads and update(). (The real
  // manager double-buffers this list so that update() never waits; a test
  // stand-in may lock.)
  std::mutex mutex_;
  std::mutex switch_mutex_;  // one switch at a time (services run on several threads)
  std::condition_variable switched_;
  std::list<Loaded> controllers_;
  std::list<Loaded*> start_, stop_;
  bool switch_pending_ = false;
  std::vector<ros::ServiceServer> services_;
};

}  // namespace controller_manager
