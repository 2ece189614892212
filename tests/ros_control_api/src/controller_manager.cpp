// Stand-in for ros_control's ControllerManager (tests only): see
// controller_manager/controller_manager.h for what it keeps of the real one.
#include <controller_manager/controller_manager.h>

#include <algorithm>
#include <chrono>
#include <map>

namespace controller_manager {

ControllerManager::ControllerManager(hardware_interface::RobotHW* robot_hw, const ros::NodeHandle& nh)
    : robot_hw_(robot_hw),
      root_nh_(nh),
      cm_nh_(nh, "controller_manager"),
      loader_("controller_interface", "controller_interface::ControllerBase") {
  services_.push_back(cm_nh_.advertiseService("load_controller", &ControllerManager::on_load, this));
  services_.push_back(cm_nh_.advertiseService("unload_controller", &ControllerManager::on_unload, this));
  services_.push_back(cm_nh_.advertiseService("switch_controller", &ControllerManager::on_switch, this));
  services_.push_back(cm_nh_.advertiseService("list_controllers", &ControllerManager::on_list, this));
}

ControllerManager::~ControllerManager() {
  for (auto& s : services_) s.shutdown();
  std::lock_guard<std::mutex> lock(mutex_);
  controllers_.clear();  // before the loader that made them
}

ControllerManager::Loaded* ControllerManager::find(const std::string& name) {
  for (Loaded& l : controllers_) {
    if (l.info.name == name) return &l;
  }
  return nullptr;
}

controller_interface::ControllerBase* ControllerManager::getControllerByName(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  Loaded* l = find(name);
  return l ? l->controller.get() : nullptr;
}

std::string ControllerManager::state_of(const controller_interface::ControllerBase& c) {
  if (c.isRunning()) return "running";
  if (c.isStopped()) return "stopped";
  if (c.isWaiting()) return "waiting";
  if (c.isAborted()) return "aborted";
  return "initialized";
}

bool ControllerManager::loadController(const std::string& name) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (find(name)) {
      ROS_ERROR("Controller '%s' is already loaded.", name.c_str());
      return false;
    }
  }
  ros::NodeHandle c_nh(root_nh_, name);
  std::string type;
  if (!c_nh.getParam("type", type)) {
    ROS_ERROR("Could not load controller '%s': no 'type' parameter in namespace '%s'.", name.c_str(),
              c_nh.getNamespace().c_str());
    return false;
  }
  Loaded loaded;
  loaded.info.name = name;
  loaded.info.type = type;
  try {
    loaded.controller = loader_.createSharedInstance(type);
  } catch (const pluginlib::PluginlibException& e) {
    ROS_ERROR("Could not load controller '%s' of type '%s': %s", name.c_str(), type.c_str(), e.what());
    return false;
  }
  // Initialised outside the lock: a URDF parse must not stall update().
  if (!loaded.controller->initRequest(robot_hw_, root_nh_, c_nh, loaded.info.claimed_resources)) {
    ROS_ERROR("Initializing controller '%s' failed", name.c_str());
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  controllers_.push_back(std::move(loaded));
  ROS_DEBUG("Successfully loaded controller '%s' of type '%s'", name.c_str(), type.c_str());
  return true;
}

bool ControllerManager::unloadController(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = std::find_if(controllers_.begin(), controllers_.end(), [&](const Loaded& l) { return l.info.name == name; });
  if (it == controllers_.end()) {
    ROS_ERROR("Could not unload controller '%s': it is not loaded.", name.c_str());
    return false;
  }
  if (it->controller->isRunning()) {
    ROS_ERROR("Could not unload controller '%s': it is still running.", name.c_str());
    return false;
  }
  controllers_.erase(it);
  return true;
}

bool ControllerManager::conflicts(const std::list<Loaded*>& start, const std::list<Loaded*>& stop) {
  // Who would own each resource after the switch: the running controllers
  // not being stopped, and those being started.
  std::map<std::string, std::string> owner;
  std::list<Loaded*> after = start;
  for (Loaded& l : controllers_) {
    if (l.controller->isRunning() && std::find(stop.begin(), stop.end(), &l) == stop.end()) after.push_back(&l);
  }
  for (const Loaded* l : after) {
    for (const auto& claim : l->info.claimed_resources) {
      for (const std::string& r : claim.resources) {
        // One owner per resource, whatever the interface (as RobotHW's
        // default checkForConflict).
        auto [it, fresh] = owner.emplace(r, l->info.name);
        if (!fresh) {
          ROS_ERROR("Resource conflict: '%s' and '%s' both claim '%s'", it->second.c_str(), l->info.name.c_str(),
                    r.c_str());
          return true;
        }
      }
    }
  }
  return false;
}

bool ControllerManager::switchController(const std::vector<std::string>& start_controllers,
                                         const std::vector<std::string>& stop_controllers, int strictness,
                                         bool /*start_asap*/, double timeout) {
  const bool strict = strictness == controller_manager_msgs::SwitchController::Request::STRICT;
  if (!strict && strictness != controller_manager_msgs::SwitchController::Request::BEST_EFFORT) {
    ROS_ERROR("Controller Manager: strictness must be BEST_EFFORT (1) or STRICT (2), not %d", strictness);
    return false;
  }
  std::lock_guard<std::mutex> one_at_a_time(switch_mutex_);  // a second caller waits its turn
  std::unique_lock<std::mutex> lock(mutex_);
  std::list<Loaded*> start, stop;
  for (const std::string& name : stop_controllers) {
    Loaded* l = find(name);
    const char* why = !l ? "it is not loaded" : !l->controller->isRunning() ? "it is not running" : nullptr;
    if (why) {
      ROS_ERROR("Could not stop controller '%s': %s", name.c_str(), why);
      if (strict) return false;
      continue;
    }
    stop.push_back(l);
  }
  for (const std::string& name : start_controllers) {
    Loaded* l = find(name);
    const bool restarting = l && std::find(stop.begin(), stop.end(), l) != stop.end();
    const char* why = !l ? "it is not loaded" : (l->controller->isRunning() && !restarting) ? "it is already running" : nullptr;
    if (why) {
      ROS_ERROR("Could not start controller '%s': %s", name.c_str(), why);
      if (strict) return false;
      continue;
    }
    start.push_back(l);
  }
  if (conflicts(start, stop)) return false;
  std::list<hardware_interface::ControllerInfo> start_info, stop_info;
  for (const Loaded* l : start) start_info.push_back(l->info);
  for (const Loaded* l : stop) stop_info.push_back(l->info);
  if (!robot_hw_->prepareSwitch(start_info, stop_info)) {
    ROS_ERROR("Could not switch controllers: the robot hardware refused the switch.");
    return false;
  }
  start_ = start;
  stop_ = stop;
  switch_pending_ = true;
  const auto wait = std::chrono::duration<double>(timeout > 0.0 ? timeout : 5.0);
  if (!switched_.wait_for(lock, wait, [this] { return !switch_pending_; })) {
    switch_pending_ = false;
    ROS_ERROR("Could not switch controllers: the control loop did not run within %.1f s.", wait.count());
    return false;
  }
  return true;
}

void ControllerManager::update(const ros::Time& time, const ros::Duration& period, bool reset_controllers) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (switch_pending_) {
    std::list<hardware_interface::ControllerInfo> start_info, stop_info;
    for (const Loaded* l : start_) start_info.push_back(l->info);
    for (const Loaded* l : stop_) stop_info.push_back(l->info);
    robot_hw_->doSwitch(start_info, stop_info);
    for (Loaded* l : stop_) l->controller->stopRequest(time);
    for (Loaded* l : start_) l->controller->startRequest(time);
    switch_pending_ = false;
    switched_.notify_all();
  }
  for (Loaded& l : controllers_) {
    if (reset_controllers && l.controller->isRunning()) {
      l.controller->stopRequest(time);
      l.controller->startRequest(time);
    }
    l.controller->updateRequest(time, period);
  }
}

bool ControllerManager::on_load(controller_manager_msgs::LoadController::Request& req,
                                controller_manager_msgs::LoadController::Response& res) {
  res.ok = loadController(req.name);
  return true;
}

bool ControllerManager::on_unload(controller_manager_msgs::UnloadController::Request& req,
                                  controller_manager_msgs::UnloadController::Response& res) {
  res.ok = unloadController(req.name);
  return true;
}

bool ControllerManager::on_switch(controller_manager_msgs::SwitchController::Request& req,
                                  controller_manager_msgs::SwitchController::Response& res) {
  res.ok = switchController(req.start_controllers, req.stop_controllers, req.strictness, req.start_asap, req.timeout);
  return true;
}

bool ControllerManager::on_list(controller_manager_msgs::ListControllers::Request& /*req*/,
                                controller_manager_msgs::ListControllers::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const Loaded& l : controllers_) {
    controller_manager_msgs::ControllerState s;
    s.name = l.info.name;
    s.type = l.info.type;
    s.state = state_of(*l.controller);
    for (const auto& claim : l.info.claimed_resources) {
      controller_manager_msgs::HardwareInterfaceResources r;
      r.hardware_interface = claim.hardware_interface;
      r.resources.assign(claim.resources.begin(), claim.resources.end());
      s.claimed_resources.push_back(r);
    }
    res.controller.push_back(s);
  }
  return true;
}

}  // namespace controller_manager
