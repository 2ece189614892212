// tool_service.h: <ns>/identify_tool (std_srvs/Trigger) on a callback queue
// and a thread of its own. Tool identification turns the wrist for tens of
// seconds; on the node's own queue it would stall the other callbacks
// (targets, parameters, the publish timer, and the nodelet's control cycle).
#pragma once

#include <ros/callback_queue.h>
#include <ros/node_handle.h>
#include <ros/service_server.h>
#include <ros/spinner.h>
#include <std_srvs/Trigger.h>

#include <functional>
#include <memory>
#include <string>

namespace fdcc_controllers {

class ToolService {
 public:
  /// Runs the identification; true with the YAML in message, or false and why.
  using Run = std::function<bool(std::string& message)>;

  /// Serves identify_tool under nh's namespace. Not real-time safe.
  ToolService(const ros::NodeHandle& nh, Run run);
  /// Waits for a running call to return (the caller cancels it first).
  ~ToolService();
  ToolService(const ToolService&) = delete;
  ToolService& operator=(const ToolService&) = delete;

 private:
  bool on_call(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);

  ros::CallbackQueue queue_;
  ros::NodeHandle nh_;
  Run run_;
  ros::ServiceServer server_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace fdcc_controllers
