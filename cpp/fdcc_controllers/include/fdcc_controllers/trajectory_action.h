// trajectory_action.h: <ns>/follow_joint_trajectory
// (control_msgs/FollowJointTrajectory) over the bridge's trajectory
// follower and goal (cpp/fdcc_bridge/trajectory_follower.h,
// trajectory_goal.h): goals checked, planned and handed to the real-time
// update; their progress judged and reported as feedback and results. On a
// callback queue and a thread of its own, so that planning a goal does not
// stall the node's other callbacks (or the nodelet's control cycle).
#pragma once

#include <actionlib/server/action_server.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <ros/callback_queue.h>
#include <ros/node_handle.h>
#include <ros/spinner.h>
#include <ros/timer.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdcc_bridge/frames.h"
#include "fdcc_bridge/realtime_core.h"
#include "fdcc_bridge/trajectory_goal.h"

namespace fdcc_controllers {

class TrajectoryAction {
 public:
  using Server = actionlib::ActionServer<control_msgs::FollowJointTrajectoryAction>;

  /// What the action needs of its controller (all outliving this).
  struct Context {
    std::string ns;
    fdcc_bridge::RealtimeCore* core = nullptr;
    const fdcc::Model* model = nullptr;
    fdcc_bridge::Frames frames;
    std::vector<std::string> joints;  // the driver's order (feedback)
    double goal_time = 1.0;           // trajectory/goal_time
    /// Why a goal cannot run now ("" if it can): tool identification owns
    /// the target meanwhile.
    std::function<std::string()> busy;
  };

  /// Serves follow_joint_trajectory under nh's namespace. Not real-time safe.
  TrajectoryAction(const ros::NodeHandle& nh, Context context);
  /// Cancels the running goal and stops serving.
  ~TrajectoryAction();
  TrajectoryAction(const TrajectoryAction&) = delete;
  TrajectoryAction& operator=(const TrajectoryAction&) = delete;

 private:
  using GoalHandle = Server::GoalHandle;
  using Result = control_msgs::FollowJointTrajectoryResult;

  void on_goal(GoalHandle handle);
  void on_cancel(GoalHandle handle);
  void on_timer(const ros::TimerEvent& event);
  /// The newest progress from the real-time side (drained into last_).
  void refresh();
  /// The goal's plan, or throws with the result code to reject it with.
  std::unique_ptr<fdcc_bridge::TrajectoryPlan> plan(const control_msgs::FollowJointTrajectoryGoal& goal,
                                                    std::optional<fdcc_bridge::TrajectoryGoal>& judge);
  void publish_feedback();
  /// Ends the active goal as cancelled (PREEMPTED for its client), saying
  /// why; `stop`: the trajectory holds where it is (else a new plan takes
  /// over from it).
  void cancel_active(const std::string& why, bool stop);
  void finish(const fdcc_bridge::GoalVerdict& verdict);

  Context c_;
  std::vector<std::string> chain_;
  ros::CallbackQueue queue_;
  ros::NodeHandle nh_;
  fdcc_bridge::TrajectoryProgress last_;
  std::optional<GoalHandle> active_;
  std::optional<fdcc_bridge::TrajectoryGoal> judge_;
  std::unique_ptr<Server> server_;
  ros::Timer timer_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace fdcc_controllers
