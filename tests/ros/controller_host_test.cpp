// controller_host_test.cpp: does what controller_manager does with the
// fdcc_controllers plugins: loads each type by name through
// pluginlib::ClassLoader<controller_interface::ControllerBase>, calls
// initRequest with a simulated UR10 RobotHW, then starting and update at
// 125 Hz in real time, while real topics, tf and services (real roscore,
// started by rostest) reach the controller.
#include <controller_interface/controller_base.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <pluginlib/class_loader.hpp>

#include "controller_test_main.h"
#include "ros_test_support.h"
#include "sim_robot_hw.h"

using namespace fdcc_test;
using controller_interface::ControllerBase;

// Allocation counting for the real-time test (tests/support).
#include "allocation_counter.h"

namespace {

constexpr double kDt = 1.0 / 125.0;
const char* const kExampleNs = "/cartesian_compliance_controller";

ControllerLoader* g_loader = nullptr;
LogCapture* g_log = nullptr;

/// Copies the parameters of namespace from (all of them) to namespace to.
void copy_params(const std::string& from, const std::string& to) {
  XmlRpc::XmlRpcValue v;
  ASSERT_TRUE(ros::param::get(from, v)) << from;
  ros::param::del(to);
  ros::param::set(to, v);
}

/// One controller on a simulated UR10, driven like controller_manager does.
class Cell {
 public:
  Cell(const std::string& type, const std::string& ns, std::vector<std::string> joints = ur10_joints(),
       const std::string& sensor_frame = "sensor_link", bool with_sensor = true)
      : hw_(joints, ur10_start(), 0.01, sensor_frame, with_sensor), nh_(ns), type_(type) {
    velocity_ = type.find("/Velocity") != std::string::npos;
    controller_ = g_loader->createSharedInstance(type);
    std::string urdf;
    ros::param::get("/robot_description", urdf);
    model_ = std::make_unique<fdcc::Model>(fdcc::Model::from_urdf(urdf, "base_link", "tcp"));
  }
  ~Cell() {
    if (controller_ && controller_->isRunning()) controller_->stopRequest(ros::Time::now());
  }

  bool init() {
    ros::NodeHandle root;
    claims_.clear();
    return controller_->initRequest(&hw_, root, nh_, claims_);
  }

  void start() {
    ASSERT_TRUE(controller_->startRequest(ros::Time::now()));
    next_ = std::chrono::steady_clock::now();
  }

  /// Runs update + the simulated servo at 125 Hz for seconds of real time;
  /// each_cycle runs before every update (e.g. to publish sensor data).
  void run(double seconds, const std::function<void()>& each_cycle = {}) {
    const int cycles = static_cast<int>(std::lround(seconds / kDt));
    for (int i = 0; i < cycles; ++i) {
      if (each_cycle) each_cycle();
      const ros::Time now = ros::Time::now();
      const ros::Duration period(next_period_ >= 0.0 ? next_period_ : kDt);
      next_period_ = -1.0;
      t_counting = count_allocations;
      controller_->updateRequest(now, period);
      t_counting = false;
      for (std::size_t j = 0; j < hw_.q.size(); ++j) {
        const double cmd = velocity_ ? hw_.velocity_cmd[j] : hw_.position_cmd[j];
        ASSERT_TRUE(std::isfinite(cmd)) << "non-finite command on joint " << j;
      }
      hw_.step(kDt, velocity_);
      if (on_step) on_step(tip());
      next_ += std::chrono::microseconds(8000);
      std::this_thread::sleep_until(next_);
    }
  }

  void stop() { ASSERT_TRUE(controller_->stopRequest(ros::Time::now())); }

  /// Steps only the simulated robot (no controller update) for seconds.
  void coast(double seconds) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / kDt)); ++i) hw_.step(kDt, velocity_);
  }

  fdcc_pose tip() const { return model_->forward_kinematics(hw_.q); }
  fdcc_pose link(const std::string& name) const { return model_->link_pose(name, hw_.q); }
  SimRobotHW& hw() { return hw_; }
  ros::NodeHandle& nh() { return nh_; }
  const ControllerBase::ClaimedResources& claims() const { return claims_; }
  std::function<void(const fdcc_pose&)> on_step;
  /// Count heap allocations inside update() (see g_allocations).
  bool count_allocations = false;
  /// The period handed to the next update only (to inject bad periods).
  void next_period(double seconds) { next_period_ = seconds; }

 private:
  double next_period_ = -1.0;
  SimRobotHW hw_;
  ros::NodeHandle nh_;
  std::string type_;
  bool velocity_ = false;
  std::shared_ptr<ControllerBase> controller_;
  std::unique_ptr<fdcc::Model> model_;
  ControllerBase::ClaimedResources claims_;
  std::chrono::steady_clock::time_point next_;
};

template <class Msg>
void publish_when_connected(ros::Publisher& pub, const Msg& msg) {
  ASSERT_TRUE(wait_for([&] { return pub.getNumSubscribers() > 0; }, 5.0)) << pub.getTopic() << " has no subscriber";
  pub.publish(msg);
}

double max_joint_change(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

const std::vector<std::string> kTypes = {
    "fdcc_controllers/CartesianComplianceController",         "fdcc_controllers/CartesianMotionController",
    "fdcc_controllers/CartesianForceController",              "fdcc_controllers/VelocityCartesianComplianceController",
    "fdcc_controllers/VelocityCartesianMotionController",     "fdcc_controllers/VelocityCartesianForceController"};

}  // namespace

TEST(Plugins, AllSixTypesAreDeclared) {
  const std::vector<std::string> declared = g_loader->getDeclaredClasses();
  for (const std::string& type : kTypes) {
    EXPECT_NE(std::find(declared.begin(), declared.end(), type), declared.end()) << type;
  }
}

TEST(Plugins, EveryTypeLoadsInitialisesHoldsStillAndPublishesItsPose) {
  for (const std::string& type : kTypes) {
    SCOPED_TRACE(type);
    const std::string ns = "/every_type/" + type.substr(type.find('/') + 1);
    copy_params(kExampleNs, ns);
    Cell cell(type, ns);
    ASSERT_TRUE(cell.init()) << g_log->all();
    ASSERT_EQ(cell.claims().size(), 1u);
    const bool velocity = type.find("/Velocity") != std::string::npos;
    EXPECT_EQ(cell.claims()[0].hardware_interface, velocity ? "hardware_interface::VelocityJointInterface"
                                                             : "hardware_interface::PositionJointInterface");
    EXPECT_EQ(cell.claims()[0].resources,
              std::set<std::string>(ur10_joints().begin(), ur10_joints().end()));
    std::mutex m;
    std::vector<geometry_msgs::PoseStamped> poses;
    ros::Subscriber sub = cell.nh().subscribe<geometry_msgs::PoseStamped>(
        "current_pose", 10, [&](const geometry_msgs::PoseStamped::ConstPtr& p) {
          std::lock_guard<std::mutex> lock(m);
          poses.push_back(*p);
        });
    const std::vector<double> q0 = cell.hw().q;
    cell.start();
    cell.run(0.5);
    EXPECT_LT(max_joint_change(cell.hw().q, q0), 1e-9) << "without targets the arm holds still";
    ASSERT_TRUE(wait_for([&] { std::lock_guard<std::mutex> lock(m); return !poses.empty(); }, 2.0))
        << "no current_pose";
    std::lock_guard<std::mutex> lock(m);
    const auto& last = poses.back();
    EXPECT_EQ(last.header.frame_id, "base_link");
    const fdcc_pose tip = cell.tip();
    EXPECT_NEAR(last.pose.position.x, tip.position[0], 1e-6);
    EXPECT_NEAR(last.pose.position.y, tip.position[1], 1e-6);
    EXPECT_NEAR(last.pose.position.z, tip.position[2], 1e-6);
    EXPECT_NEAR(std::abs(last.pose.orientation.x * tip.orientation[0] + last.pose.orientation.y * tip.orientation[1] +
                         last.pose.orientation.z * tip.orientation[2] + last.pose.orientation.w * tip.orientation[3]),
                1.0, 1e-9);
  }
}

/// A target 50 mm away along base x: reached, no overshoot, straight.
void reach_50mm(const std::string& type, const std::string& ns) {
  copy_params(kExampleNs, ns);
  Cell cell(type, ns);
  ASSERT_TRUE(cell.init()) << g_log->all();
  ros::Publisher pub = cell.nh().advertise<geometry_msgs::PoseStamped>("target_frame", 1);
  const fdcc_pose start = cell.tip();
  fdcc_pose target = start;
  target.position[0] += 0.05;
  const Vec3 dir = {1, 0, 0};
  double progress_max = 0.0, lateral_max = 0.0;
  cell.on_step = [&](const fdcc_pose& tip) {
    const Vec3 d = sub(position(tip), position(start));
    progress_max = std::max(progress_max, dot(d, dir));
    lateral_max = std::max(lateral_max, std::hypot(d[1], d[2]));
  };
  cell.start();
  publish_when_connected(pub, pose_msg(target, "base_link"));
  cell.run(4.0);
  const double error = norm(sub(position(cell.tip()), position(target)));
  EXPECT_LT(error, 0.5e-3) << "final distance to the target (m)";
  EXPECT_LT(progress_max, 0.05 + 0.2e-3) << "overshoot beyond the target (m)";
  EXPECT_LT(lateral_max, 2e-3) << "deviation from the straight line (m)";
}

TEST(Targets, A50mmTargetIsReachedWithoutOvershootOnThePositionInterface) {
  reach_50mm("fdcc_controllers/CartesianComplianceController", "/reach/position");
}

TEST(Targets, A50mmTargetIsReachedWithoutOvershootOnTheVelocityInterface) {
  reach_50mm("fdcc_controllers/VelocityCartesianComplianceController", "/reach/velocity");
}

TEST(Targets, MotionControllerReachesTheTarget) {
  reach_50mm("fdcc_controllers/CartesianMotionController", "/reach/motion");
}

TEST(Targets, StoppingMidMotionLeavesTheArmStill) {
  for (const std::string type :
       {"fdcc_controllers/CartesianComplianceController", "fdcc_controllers/VelocityCartesianComplianceController"}) {
    SCOPED_TRACE(type);
    const bool velocity = type.find("/Velocity") != std::string::npos;
    const std::string ns = velocity ? "/stopping/velocity" : "/stopping/position";
    copy_params(kExampleNs, ns);
    Cell cell(type, ns);
    ASSERT_TRUE(cell.init());
    ros::Publisher pub = cell.nh().advertise<geometry_msgs::PoseStamped>("target_frame", 1);
    fdcc_pose target = cell.tip();
    target.position[0] += 0.2;
    const std::vector<double> q0 = cell.hw().q;
    cell.start();
    publish_when_connected(pub, pose_msg(target, "base_link"));
    cell.run(0.5);
    ASSERT_GT(max_joint_change(cell.hw().q, q0), 1e-3) << "moving when stopped";
    cell.stop();
    for (std::size_t j = 0; j < q0.size(); ++j) {
      if (velocity) {
        EXPECT_EQ(cell.hw().velocity_cmd[j], 0.0);
      } else {
        EXPECT_EQ(cell.hw().position_cmd[j], cell.hw().q[j]);
      }
    }
    const std::vector<double> at_stop = cell.hw().q;
    cell.coast(0.5);
    EXPECT_LT(max_joint_change(cell.hw().q, at_stop), 1e-12) << "the arm stays where it stopped";
  }
}

TEST(Targets, ATargetInAnotherTfFrameIsTransformed) {
  copy_params(kExampleNs, "/tf_target");
  Cell cell("fdcc_controllers/CartesianComplianceController", "/tf_target");
  ASSERT_TRUE(cell.init());
  // work_table: 0.2 m, -0.1 m, 0.05 m from base_link, turned 90 deg about z.
  tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = "base_link";
  t.child_frame_id = "work_table";
  t.transform.translation.x = 0.2;
  t.transform.translation.y = -0.1;
  t.transform.translation.z = 0.05;
  t.transform.rotation.z = std::sqrt(0.5);
  t.transform.rotation.w = std::sqrt(0.5);
  broadcaster.sendTransform(t);
  // The desired base pose: 30 mm along y, -20 mm along z, same orientation.
  const fdcc_pose start = cell.tip();
  const Vec3 goal = {start.position[0], start.position[1] + 0.03, start.position[2] - 0.02};
  // Express it in work_table: p_table = Rz(-90) (p_base - origin); q_table = q_z(-90) * q_base.
  const Vec3 rel = sub(goal, {0.2, -0.1, 0.05});
  fdcc_pose in_table{};
  in_table.position[0] = rel[1];
  in_table.position[1] = -rel[0];
  in_table.position[2] = rel[2];
  const double s = std::sqrt(0.5);
  const double* qb = start.orientation;  // q_table = (0,0,-s,s) * q_base
  const double aw = s, ax = 0, ay = 0, az = -s;
  in_table.orientation[3] = aw * qb[3] - ax * qb[0] - ay * qb[1] - az * qb[2];
  in_table.orientation[0] = aw * qb[0] + ax * qb[3] + ay * qb[2] - az * qb[1];
  in_table.orientation[1] = aw * qb[1] - ax * qb[2] + ay * qb[3] + az * qb[0];
  in_table.orientation[2] = aw * qb[2] + ax * qb[1] - ay * qb[0] + az * qb[3];
  ros::Publisher pub = cell.nh().advertise<geometry_msgs::PoseStamped>("target_frame", 1);
  cell.start();
  // Give the controller's tf listener the static transform first; a target
  // that still arrives before it is rejected, so it is sent again for 2 s.
  ros::Duration(0.5).sleep();
  publish_when_connected(pub, pose_msg(in_table, "work_table"));
  int cycle = 0;
  cell.run(4.0, [&] {
    if (++cycle % 50 == 0 && cycle <= 250) pub.publish(pose_msg(in_table, "work_table"));
  });
  EXPECT_LT(norm(sub(position(cell.tip()), goal)), 0.5e-3) << g_log->all();
}

TEST(Sensor, APushDeflectsByForceOverStiffnessAndTaringRemovesABias) {
  copy_params(kExampleNs, "/push");
  Cell cell("fdcc_controllers/CartesianComplianceController", "/push");
  ASSERT_TRUE(cell.init());
  ros::Publisher sensor = cell.nh().advertise<geometry_msgs::WrenchStamped>("ft_sensor_wrench", 10);
  ASSERT_TRUE(wait_for([&] { return sensor.getNumSubscribers() > 0; }, 5.0));
  const fdcc_pose start = cell.tip();
  // 10 N along the sensor's z axis: through the tcp (no torque there), so
  // the tcp deflects by F / c = 10 / 500 = 20 mm along the force.
  Vec3 force_s = {0, 0, 10.0};
  Vec3 torque_s = {0, 0, 0};
  auto publish_sensor = [&] { sensor.publish(wrench_msg(force_s, torque_s, "sensor_link")); };
  cell.start();
  const Vec3 push_dir = axis(cell.link("sensor_link"), 2);
  cell.run(4.0, publish_sensor);
  const Vec3 d = sub(position(cell.tip()), position(start));
  EXPECT_NEAR(dot(d, push_dir), 10.0 / 500.0, 0.3e-3) << "deflection along the push (m)";
  EXPECT_LT(norm(sub(d, {push_dir[0] * dot(d, push_dir), push_dir[1] * dot(d, push_dir),
                          push_dir[2] * dot(d, push_dir)})),
            0.5e-3)
      << "deflection across the push (m)";

  // A constant bias (e.g. a cable) is taken as the new zero: the arm returns.
  force_s = {3.0, -2.0, 10.0};
  torque_s = {0.2, 0.1, -0.1};
  cell.run(0.5, publish_sensor);
  ros::ServiceClient taring = cell.nh().serviceClient<std_srvs::Trigger>("signal_taring");
  ASSERT_TRUE(taring.waitForExistence(ros::Duration(5.0)));
  std_srvs::Trigger srv;
  std::thread caller([&] { taring.call(srv); });
  cell.run(0.2, publish_sensor);  // the tare happens in update()
  caller.join();
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  cell.run(4.0, publish_sensor);
  EXPECT_LT(norm(sub(position(cell.tip()), position(start))), 0.5e-3) << "back at the target after taring";
}

/// Twenty sensor messages a cycle, ten of 20 N then ten of 0 N along the
/// sensor's z: averaged (the default) the controller feels their mean, 10
/// N, and yields 10 / 500 = 20 mm; with ft_sensor_averaging false it takes
/// the newest, mostly 0 N.
double yield_to_twenty_messages_a_cycle(const std::string& ns, bool averaging) {
  copy_params(kExampleNs, ns);
  ros::param::set(ns + "/ft_sensor_averaging", averaging);
  Cell cell("fdcc_controllers/CartesianComplianceController", ns);
  EXPECT_TRUE(cell.init()) << g_log->all();
  ros::Publisher sensor = cell.nh().advertise<geometry_msgs::WrenchStamped>("ft_sensor_wrench", 100);
  EXPECT_TRUE(wait_for([&] { return sensor.getNumSubscribers() > 0; }, 5.0));
  const fdcc_pose start = cell.tip();
  cell.start();
  const Vec3 push_dir = axis(cell.link("sensor_link"), 2);
  g_allocations = 0;
  cell.count_allocations = true;  // the accumulator is bounded: none in update()
  cell.run(4.0, [&] {
    for (int i = 0; i < 20; ++i) sensor.publish(wrench_msg({0, 0, i < 10 ? 20.0 : 0.0}, {0, 0, 0}, "sensor_link"));
    // Let them arrive before the update, as a sensor's messages between two
    // control cycles do.
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  });
  cell.count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0) << "allocations in update() with twenty messages a cycle";
  return dot(sub(position(cell.tip()), position(start)), push_dir);
}

TEST(Sensor, EachUpdateTakesTheMeanOfTheMessagesSinceTheLast) {
  EXPECT_NEAR(yield_to_twenty_messages_a_cycle("/averaged", true), 10.0 / 500.0, 3e-3)
      << "the mean of the cycle's messages (m)";
  EXPECT_LT(yield_to_twenty_messages_a_cycle("/newest", false), 8e-3) << "the newest message, mostly 0 N (m)";
}

/// A 1 kHz sensor publishing 20 N + 10 N sin(2 pi f t) along its z while
/// the controller runs at 125 Hz: the deviation of what the controller
/// used (measured_wrench, sampled once a cycle) from the 20 N offset, RMS,
/// with the mean of each cycle's messages or the newest alone.
double reading_ripple(double frequency, bool averaging) {
  const std::string ns = "/alias/" + std::to_string(static_cast<int>(frequency)) + (averaging ? "/mean" : "/newest");
  copy_params(kExampleNs, ns);
  ros::param::set(ns + "/ft_sensor_averaging", averaging);
  ros::param::set(ns + "/publish_rate", 125.0);
  Cell cell("fdcc_controllers/CartesianComplianceController", ns);
  EXPECT_TRUE(cell.init()) << g_log->all();
  ros::Publisher sensor = cell.nh().advertise<geometry_msgs::WrenchStamped>("ft_sensor_wrench", 100);
  std::mutex mutex;
  std::vector<double> used;
  bool recording = false;
  ros::Subscriber sub = cell.nh().subscribe<geometry_msgs::WrenchStamped>(
      "measured_wrench", 100, [&](const geometry_msgs::WrenchStamped::ConstPtr& m) {
        const auto& f = m->wrench.force;
        std::lock_guard<std::mutex> lock(mutex);
        if (recording) used.push_back(std::sqrt(f.x * f.x + f.y * f.y + f.z * f.z));
      });
  EXPECT_TRUE(wait_for([&] { return sensor.getNumSubscribers() > 0; }, 5.0));
  std::atomic<bool> publishing{true};
  std::thread publisher([&] {
    const auto t0 = std::chrono::steady_clock::now();
    auto next = t0;
    while (publishing) {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      sensor.publish(wrench_msg({0, 0, 20.0 + 10.0 * std::sin(2.0 * M_PI * frequency * t)}, {0, 0, 0}, "sensor_link"));
      next += std::chrono::microseconds(1000);
      std::this_thread::sleep_until(next);
    }
  });
  cell.start();
  cell.run(0.5);
  {
    std::lock_guard<std::mutex> lock(mutex);
    recording = true;
  }
  cell.run(2.5);
  publishing = false;
  publisher.join();
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_GT(used.size(), 150u) << "measured_wrench samples";
  double sum = 0.0;
  for (double f : used) sum += (f - 20.0) * (f - 20.0);
  return used.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(used.size()));
}

/// Vibration above half the control rate folds into the controller's band
/// when only the newest message is used: 120 Hz at 125 Hz becomes a 5 Hz
/// ripple of nearly the full 10 N, 250 Hz a constant bias. The mean of the
/// cycle's eight messages (a box filter) removes most of it; 40 Hz is in
/// the band and passes either way.
TEST(Sensor, TheMeanOfEachCyclesMessagesKeepsVibrationAboveHalfTheRateFromFoldingIn) {
  char line[160];
  std::string table =
      "1 kHz sensor, 20 N + 10 N sin(2 pi f t) along z; controller at 125 Hz\n"
      "RMS deviation from 20 N of the reading each update used (measured_wrench)\n";
  std::snprintf(line, sizeof line, "%8s %12s %12s %8s\n", "f (Hz)", "newest (N)", "mean (N)", "ratio");
  table += line;
  for (const double f : {40.0, 120.0, 250.0}) {
    const double newest = reading_ripple(f, false);
    const double mean = reading_ripple(f, true);
    std::snprintf(line, sizeof line, "%8.0f %12.2f %12.2f %8.3f\n", f, newest, mean, mean / newest);
    table += line;
    if (f == 40.0) {
      // In the band: both pass most of it (a box of 8 at 1 kHz keeps 84 %).
      EXPECT_GT(newest, 5.0);
      EXPECT_GT(mean, 4.0);
    }
    if (f == 120.0) {
      EXPECT_GT(newest, 4.0) << "the 5 Hz alias of the newest sample";
      EXPECT_LT(mean, 0.2 * newest) << "the averaged reading's alias at most a fifth";
    }
    // At twice the rate the newest sample's phase sets a bias (small if it
    // happens to sample near the zero crossings); the mean removes it.
    if (f == 250.0 && newest > 3.0) {
      EXPECT_LT(mean, 0.2 * newest);
    }
  }
  record_measurement("aliasing", table);
}

/// The sensor read through the hardware's ForceTorqueSensorInterface
/// (ft_sensor_handle), in the same cycle as the joints: a 10 N push yields
/// F / K without a topic, without an allocation in update(); a NaN reading
/// is held as a NaN message is (the last good reading; once it is older
/// than ft_sensor_timeout the sensor is lost and the controller holds).
TEST(SensorHandle, APushThroughTheHardwaresHandleYieldsByForceOverStiffnessAndANaNIsHeld) {
  copy_params(kExampleNs, "/handle");
  ros::param::set("/handle/ft_sensor_handle", "wrench");
  Cell cell("fdcc_controllers/CartesianComplianceController", "/handle");
  ASSERT_TRUE(cell.init()) << g_log->all();
  ASSERT_EQ(cell.claims().size(), 2u);
  EXPECT_EQ(cell.claims()[0].hardware_interface, "hardware_interface::PositionJointInterface");
  EXPECT_EQ(cell.claims()[1].hardware_interface, "hardware_interface::ForceTorqueSensorInterface");
  EXPECT_TRUE(cell.claims()[1].resources.empty()) << "reading a sensor claims nothing";
  ros::Publisher topic = cell.nh().advertise<geometry_msgs::WrenchStamped>("ft_sensor_wrench", 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(topic.getNumSubscribers(), 0u) << "with a handle the topic is not subscribed";
  const fdcc_pose start = cell.tip();
  cell.start();
  const Vec3 push_dir = axis(cell.link("sensor_link"), 2);
  cell.hw().force = {0, 0, 10.0};
  g_allocations = 0;
  cell.count_allocations = true;
  cell.run(4.0);
  cell.count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0) << "allocations in update() with the sensor handle";
  const double yielded = dot(sub(position(cell.tip()), position(start)), push_dir);
  EXPECT_NEAR(yielded, 10.0 / 500.0, 0.3e-3) << "F / K along the push (m)";

  // NaN for 40 ms (within ft_sensor_timeout 0.1 s): the last good 10 N holds.
  g_log->clear();
  cell.hw().force = {0, 0, std::nan("")};
  cell.run(0.04);
  EXPECT_NEAR(dot(sub(position(cell.tip()), position(start)), push_dir), yielded, 0.2e-3) << "held (m)";
  ASSERT_TRUE(wait_for([&] { return !g_log->find("non-finite readings of sensor handle 'wrench'").empty(); }, 2.0))
      << g_log->all();
  // NaN for longer: the reading goes stale, the sensor is lost and the
  // controller holds the tool where it is (it does not spring back).
  cell.run(3.0);
  EXPECT_NEAR(dot(sub(position(cell.tip()), position(start)), push_dir), yielded, 0.5e-3) << "held (m)";
  EXPECT_FALSE(g_log->find("no good reading from sensor handle 'wrench' for more than 0.1 s: sensor lost").empty())
      << g_log->all();
  // A good reading again (5 N) ends the hold at the next target.
  cell.hw().force = {0, 0, 5.0};
  cell.run(1.0);
  EXPECT_NEAR(dot(sub(position(cell.tip()), position(start)), push_dir), yielded, 0.5e-3) << "held until a target";
  ros::Publisher target = cell.nh().advertise<geometry_msgs::PoseStamped>("target_frame", 1);
  publish_when_connected(target, pose_msg(start, "base_link"));
  cell.run(3.0);
  EXPECT_NEAR(dot(sub(position(cell.tip()), position(start)), push_dir), 5.0 / 500.0, 0.5e-3);
}

/// What init says about a sensor handle it cannot use, naming the parameter.
TEST(SensorHandle, AHandleItCannotUseIsAClearError) {
  struct Case {
    std::string name, frame;
    bool with_sensor, ref_link_given;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"nope", "sensor_link", true, true, "parameter 'ft_sensor_handle': 'nope' is not a sensor of the robot (it has 'wrench')"},
      {"wrench", "sensor_link", false, true, "parameter 'ft_sensor_handle': 'wrench': the robot exposes no hardware_interface::ForceTorqueSensorInterface"},
      {"wrench", "tool0_controller", true, false, "parameter 'ft_sensor_handle': the sensor handle 'wrench' reads in 'tool0_controller', which is not a link of robot_description"},
      {"wrench", "tool0", true, true, "parameter 'ft_sensor_ref_link': is 'sensor_link' but the sensor handle 'wrench' reads in the link 'tool0'"},
  };
  int k = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name + " in " + c.frame);
    const std::string ns = "/bad_handle/" + std::to_string(k++);
    copy_params(kExampleNs, ns);
    ros::param::set(ns + "/ft_sensor_handle", c.name);
    if (!c.ref_link_given) ros::param::del(ns + "/ft_sensor_ref_link");
    g_log->clear();
    Cell cell("fdcc_controllers/CartesianComplianceController", ns, ur10_joints(), c.frame, c.with_sensor);
    EXPECT_FALSE(cell.init());
    EXPECT_FALSE(g_log->find(c.expected, ros::console::levels::Error).empty()) << g_log->all();
  }
  // A driver's own frame taken as the link the user names (the README's
  // UR driver example: handle 'wrench' in tool0_controller, which is tool0
  // with a zero TCP on the pendant), and the sensor's own link found from
  // the handle.
  for (const std::string frame : {"tool0_controller", "sensor_link"}) {
    const std::string ns = "/good_handle/" + frame;
    copy_params(kExampleNs, ns);
    ros::param::set(ns + "/ft_sensor_handle", "wrench");
    if (frame == "tool0_controller") ros::param::set(ns + "/ft_sensor_ref_link", "tool0");
    if (frame == "sensor_link") ros::param::del(ns + "/ft_sensor_ref_link");
    Cell cell("fdcc_controllers/CartesianComplianceController", ns, ur10_joints(), frame);
    EXPECT_TRUE(cell.init()) << frame << ": " << g_log->all();
  }
}

TEST(Force, TheForceControllerMovesAlongTheTargetWrench) {
  copy_params("/cartesian_force_controller", "/force");
  Cell cell("fdcc_controllers/CartesianForceController", "/force");
  ASSERT_TRUE(cell.init()) << g_log->all();
  ros::Publisher pub = cell.nh().advertise<geometry_msgs::WrenchStamped>("target_wrench", 1);
  const fdcc_pose start = cell.tip();
  const Vec3 dir = axis(start, 0);  // hand frame x
  cell.start();
  publish_when_connected(pub, wrench_msg({5.0, 0, 0}, {0, 0, 0}, ""));
  cell.run(1.0);
  const Vec3 d = sub(position(cell.tip()), position(start));
  const double along = dot(d, dir);
  // Steady speed F / k = 5 / 310 m/s: about 16 mm in a second.
  EXPECT_GT(along, 8e-3);
  EXPECT_LT(along, 20e-3);
  EXPECT_LT(norm(sub(d, {dir[0] * along, dir[1] * along, dir[2] * along})), 0.1 * along) << "moves along the force";
}

/// A floor `gap` ahead of the tool's start along `down`, of stiffness k:
/// the normal force and what the sensor reads of it (sensor axes, with its
/// moment about the sensor), for the simulated arm where it is now.
struct FloorReading {
  double normal;
  double depth;  // m past the floor
  Vec3 force, torque;
};
FloorReading floor_reading(Cell& cell, const fdcc_pose& start, const Vec3& down, double k, double gap) {
  const fdcc_pose tip = cell.tip();
  const double depth = dot(sub(position(tip), position(start)), down) - gap;
  const double normal = depth > 0.0 ? k * depth : 0.0;
  // The floor pushes back against `down`, at the tcp.
  const fdcc_pose s = cell.link("sensor_link");
  const Vec3 f = {-down[0] * normal, -down[1] * normal, -down[2] * normal};
  const Vec3 r = sub(position(tip), position(s));
  const Vec3 m = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
  return {normal, depth, {dot(f, axis(s, 0)), dot(f, axis(s, 1)), dot(f, axis(s, 2))},
          {dot(m, axis(s, 0)), dot(m, axis(s, 1)), dot(m, axis(s, 2))}};
}

/// The force controller pressing 10 N on a 2e5 N/m floor 3 mm ahead of the
/// tool (the sensor's reading computed each cycle from the simulated arm
/// and sent as a message): without the stabilizer the floor throws the tool
/// off again and again; with it (on by default) the press settles within
/// 10 % of the target, and <ns>/stabilizer says which axis it damped.
std::vector<double> press_the_floor(const std::string& ns, bool stabilizer, std::vector<double>* scales,
                                    const std::function<void(Cell&)>& before_start = {}) {
  copy_params("/cartesian_force_controller", ns);
  ros::param::set(ns + "/stabilizer/enabled", stabilizer);
  Cell cell("fdcc_controllers/CartesianForceController", ns);
  EXPECT_TRUE(cell.init()) << g_log->all();
  ros::Publisher sensor = cell.nh().advertise<geometry_msgs::WrenchStamped>("ft_sensor_wrench", 10);
  ros::Publisher target = cell.nh().advertise<geometry_msgs::WrenchStamped>("target_wrench", 1);
  std::mutex mutex;
  ros::Subscriber state = cell.nh().subscribe<std_msgs::Float64MultiArray>(
      "stabilizer", 10, [&](const std_msgs::Float64MultiArray::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(mutex);
        if (msg->data.size() == 7) scales->assign(msg->data.begin(), msg->data.end());
      });
  EXPECT_TRUE(wait_for([&] { return sensor.getNumSubscribers() > 0; }, 5.0));
  const fdcc_pose start = cell.tip();
  const Vec3 down = axis(start, 2);
  std::vector<double> forces;
  auto publish_reading = [&] {
    const FloorReading r = floor_reading(cell, start, down, 2e5, 0.003);
    forces.push_back(r.normal);
    sensor.publish(wrench_msg(r.force, r.torque, "sensor_link"));
  };
  if (before_start) before_start(cell);
  cell.start();
  publish_when_connected(target, wrench_msg({0, 0, 10.0}, {0, 0, 0}, ""));
  cell.run(3.0, publish_reading);
  return forces;
}

TEST(Contact, APressOnAStiffFloorSettlesWithTheStabilizerAndBouncesWithout) {
  std::vector<double> scales;
  const std::vector<double> off = press_the_floor("/press_off", false, &scales);
  auto touch = [](const std::vector<double>& f) {
    return std::find_if(f.begin(), f.end(), [](double x) { return x > 1.0; }) - f.begin();
  };
  const std::ptrdiff_t t_off = touch(off);
  ASSERT_LT(t_off, 150) << "no touch within 1.2 s";
  EXPECT_TRUE(std::any_of(off.begin() + t_off + 40, off.end(), [](double f) { return f == 0.0; }))
      << "without the stabilizer the floor should throw the tool off";

  scales.clear();
  const std::vector<double> on = press_the_floor("/press_on", true, &scales);
  const std::ptrdiff_t t_on = touch(on);
  std::string trace;
  for (std::size_t i = t_on; i < on.size() && i < static_cast<std::size_t>(t_on) + 120; ++i) trace += std::to_string(static_cast<int>(on[i])) + " ";
  ASSERT_LT(t_on, 150) << "no touch within 1.2 s";
  EXPECT_TRUE(std::none_of(on.begin() + t_on + 40, on.end(), [](double f) { return f == 0.0; }))
      << "contact lost after the first touch with the stabilizer: " << trace;
  for (auto f = on.end() - 125; f != on.end(); ++f) EXPECT_NEAR(*f, 10.0, 1.0) << "the last second's force (N)";
  ASSERT_TRUE(wait_for([&] { return scales.size() == 7; }, 2.0)) << "nothing on <ns>/stabilizer";
  EXPECT_GT(*std::max_element(scales.begin(), scales.begin() + 3), 2.0) << "a damped translation axis";
  EXPECT_GT(scales[6], 1.0) << "past the edge of stability without it";
}

/// How a cell's sensor dies: its topic goes silent, its hardware handle
/// reads NaN, or it repeats its last reading bit for bit.
enum class Death { kSilentTopic, kNanHandle, kFrozenHandle };

/// The force controller presses 10 N on a floor of stiffness k, 3 mm
/// ahead (reached in about 0.1 s); `pressing` s in, its sensor dies.
/// Returns how much further (m) the tool went in the next `watched` s
/// (unheld it goes on at about 30 mm/s), and the floor's force at the end.
std::pair<double, double> press_and_lose(const std::string& ns, double k, Death death, double pressing,
                                         double watched) {
  copy_params("/cartesian_force_controller", ns);
  const bool handle = death != Death::kSilentTopic;
  if (handle) ros::param::set(ns + "/ft_sensor_handle", "wrench");
  if (death == Death::kFrozenHandle) ros::param::set(ns + "/ft_sensor_freeze_timeout", 0.05);
  Cell cell("fdcc_controllers/CartesianForceController", ns);
  EXPECT_TRUE(cell.init()) << g_log->all();
  ros::Publisher sensor = cell.nh().advertise<geometry_msgs::WrenchStamped>("ft_sensor_wrench", 10);
  ros::Publisher target = cell.nh().advertise<geometry_msgs::WrenchStamped>("target_wrench", 1);
  if (!handle) {
    EXPECT_TRUE(wait_for([&] { return sensor.getNumSubscribers() > 0; }, 5.0));
  }
  const fdcc_pose start = cell.tip();
  const Vec3 down = axis(start, 2);
  bool alive = true;
  double noise = 1e-3;
  FloorReading last{};
  auto read = [&] {
    last = floor_reading(cell, start, down, k, 0.003);
    if (!handle) {
      if (alive) sensor.publish(wrench_msg(last.force, last.torque, "sensor_link"));
    } else if (alive) {
      // A live sensor's noise (1 mN): never the same reading bit for bit.
      noise = -noise;
      cell.hw().force = {last.force[0] + noise, last.force[1], last.force[2]};
      cell.hw().torque = last.torque;
    } else if (death == Death::kNanHandle) {
      cell.hw().force = {std::nan(""), 0, 0};
    }
    // (A frozen driver leaves the reading it had when it died.)
  };
  cell.start();
  publish_when_connected(target, wrench_msg({0, 0, 10.0}, {0, 0, 0}, ""));
  cell.run(pressing, read);
  EXPECT_NEAR(last.normal, 10.0, 1.0) << "pressing before the loss";
  const double at_loss = last.depth;
  alive = false;
  double deepest = at_loss;
  cell.run(watched, [&] {
    read();
    deepest = std::max(deepest, last.depth);
  });
  return {deepest - at_loss, last.normal};
}

/// A sensor that dies while pressing (issue "Fail safe"): through the topic
/// and through the hardware handle, at 1e4 to 1e6 N/m, the tool goes at most
/// 0.5 mm further, still pressing; the warning names how the sensor died.
/// The first press is the (4 s pressing, 3 s watched); the others
/// are shorter (2.5 s and 1.5 s: the stiff floor's press is within 1 N of
/// 10 N by 2.5 s, and an unheld tool would be 45 mm further), as each runs
/// in real time.
TEST(FailSafe, APressWhoseSensorDiesHoldsTheToolWhereItIs) {
  int i = 0;
  for (Death death : {Death::kSilentTopic, Death::kNanHandle, Death::kFrozenHandle}) {
    for (double k : {1e4, 1e5, 1e6}) {
      SCOPED_TRACE("death " + std::to_string(static_cast<int>(death)) + ", k " + std::to_string(k));
      g_log->clear();
      const bool first = i == 0;
      const auto [further, force] =
          press_and_lose("/lose_" + std::to_string(i++), k, death, first ? 4.0 : 2.5, first ? 3.0 : 1.5);
      EXPECT_LT(further, 0.5e-3) << "m further into the part after the loss";
      EXPECT_GT(force, 5.0) << "still pressing as it was";
      const char* said = death == Death::kSilentTopic    ? "no ft_sensor_wrench for more than 0.1 s: sensor lost"
                         : death == Death::kNanHandle    ? "for more than 0.1 s: sensor lost"
                                                         : "repeated one reading bit for bit";
      EXPECT_TRUE(wait_for([&] { return !g_log->find(said).empty(); }, 2.0)) << g_log->all();
    }
  }
}

/// /diagnostics (diagnostic_updater): one status named after the
/// controller's namespace; a lost sensor is an ERROR within a second, and
/// OK again once it is back and a target arrives.
TEST(Diagnostics, ALostSensorIsAnErrorUntilItIsBackAndATargetArrives) {
  copy_params(kExampleNs, "/diag");
  Cell cell("fdcc_controllers/CartesianComplianceController", "/diag");
  ASSERT_TRUE(cell.init()) << g_log->all();
  std::mutex m;
  int level = -1;
  std::string message;
  double rate = 0.0;  // the highest control rate reported (after the run, none is)
  ros::Subscriber diagnostics = cell.nh().subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 20, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
        for (const auto& s : msg->status) {
          if (s.name.find("/diag") == std::string::npos) continue;
          std::lock_guard<std::mutex> lock(m);
          level = s.level;
          message = s.message;
          for (const auto& kv : s.values) {
            if (kv.key == "control rate (Hz)") rate = std::max(rate, std::stod(kv.value));
          }
        }
      });
  ros::Publisher sensor = cell.nh().advertise<geometry_msgs::WrenchStamped>("ft_sensor_wrench", 10);
  ASSERT_TRUE(wait_for([&] { return sensor.getNumSubscribers() > 0; }, 5.0));
  const fdcc_pose start = cell.tip();
  cell.start();
  double noise = 1e-3;
  auto live = [&] {
    noise = -noise;
    sensor.publish(wrench_msg({noise, 0, 0}, {0, 0, 0}, "sensor_link"));
  };
  auto seen = [&](int want) {
    std::lock_guard<std::mutex> lock(m);
    return level == want;
  };
  // The rate is counted over whole seconds and published once a second:
  // 3.5 s of running hold a whole second of updates and a publication after it.
  cell.run(3.5, live);
  EXPECT_TRUE(wait_for([&] { return seen(diagnostic_msgs::DiagnosticStatus::OK); }, 2.0)) << message;
  {
    std::lock_guard<std::mutex> lock(m);
    EXPECT_NEAR(rate, 125.0, 15.0) << "the control rate it reports";
  }
  cell.run(1.0);  // the sensor silent
  EXPECT_TRUE(wait_for([&] { return seen(diagnostic_msgs::DiagnosticStatus::ERROR); }, 0.5)) << message;
  {
    std::lock_guard<std::mutex> lock(m);
    EXPECT_EQ(message, "holding: the sensor was lost");
  }
  ros::Publisher target = cell.nh().advertise<geometry_msgs::PoseStamped>("target_frame", 1);
  ASSERT_TRUE(wait_for([&] { return target.getNumSubscribers() > 0; }, 5.0));
  cell.run(0.5, live);
  EXPECT_TRUE(seen(diagnostic_msgs::DiagnosticStatus::ERROR)) << "back, but holding until a target";
  target.publish(pose_msg(start, "base_link"));
  cell.run(1.0, live);
  EXPECT_TRUE(wait_for([&] { return seen(diagnostic_msgs::DiagnosticStatus::OK); }, 2.0)) << message;
}

/// The stabilizer's rows are live in dynamic_reconfigure: a margin below 1
/// is rejected, a largest scale of 1.5 holds in the press (the floor then
/// throws the tool off).
TEST(Contact, TheStabilizersParametersAreLive) {
  std::vector<double> scales;
  const std::vector<double> f = press_the_floor("/press_reconfigure", true, &scales, [](Cell& cell) {
    ros::ServiceClient set =
        cell.nh().serviceClient<dynamic_reconfigure::Reconfigure>("stabilizer/set_parameters");
    ASSERT_TRUE(set.waitForExistence(ros::Duration(5.0)));
    auto request = [&](const char* name, double value) {
      dynamic_reconfigure::Reconfigure srv;
      dynamic_reconfigure::DoubleParameter d;
      d.name = name;
      d.value = value;
      srv.request.config.doubles.push_back(d);
      EXPECT_TRUE(set.call(srv));
      for (const auto& echoed : srv.response.config.doubles) {
        if (echoed.name == name) return echoed.value;
      }
      return std::nan("");
    };
    EXPECT_EQ(request("margin", 0.5), 2.0) << "a margin below 1 is rejected, the old one stays";
    EXPECT_EQ(request("max_scale", 1.5), 1.5);
  });
  ASSERT_TRUE(wait_for([&] { return scales.size() == 7; }, 2.0)) << "nothing on <ns>/stabilizer";
  for (std::size_t i = 0; i < 6; ++i) EXPECT_LE(scales[i], 1.5 + 1e-9) << "axis " << i;
  const auto first = std::find_if(f.begin(), f.end(), [](double x) { return x > 1.0; });
  ASSERT_NE(first, f.end());
  EXPECT_TRUE(std::any_of(first + std::min<std::ptrdiff_t>(40, f.end() - first), f.end(),
                          [](double x) { return x == 0.0; }))
      << "held at 1.5 times the damping the floor throws the tool off";
}

TEST(BadConfigurations, EachFailsInitWithItsParameterNamed) {
  struct Case {
    std::string what;
    std::function<void(const std::string& ns)> mutate;
    std::string parameter;
  };
  auto set = [](const std::string& key, const XmlRpc::XmlRpcValue& v) {
    return [key, v](const std::string& ns) { ros::param::set(ns + "/" + key, v); };
  };
  auto joints_without = [](const std::string& drop, const std::string& add) {
    return [drop, add](const std::string& ns) {
      std::vector<std::string> j;
      for (const auto& name : ur10_joints()) {
        if (name != drop) j.push_back(name);
      }
      if (!add.empty()) j.push_back(add);
      ros::param::set(ns + "/joints", j);
    };
  };
  const std::vector<Case> cases = {
      {"no joints", [](const std::string& ns) { ros::param::del(ns + "/joints"); }, "joints"},
      {"a joint missing", joints_without("wrist_3_joint", ""), "joints"},
      {"a joint not on the chain", joints_without("", "gripper_finger_joint"), "joints"},
      {"joints is not a list", set("joints", XmlRpc::XmlRpcValue("shoulder_pan_joint")), "joints"},
      {"unknown end-effector link", set("end_effector_link", XmlRpc::XmlRpcValue("flange_of_nothing")),
       "end_effector_link"},
      {"no end-effector link", [](const std::string& ns) { ros::param::del(ns + "/end_effector_link"); },
       "end_effector_link"},
      {"unknown base link", set("robot_base_link", XmlRpc::XmlRpcValue("world_of_nothing")), "robot_base_link"},
      {"negative stiffness", set("stiffness/trans_x", XmlRpc::XmlRpcValue(-5.0)), "stiffness/trans_x"},
      {"zero mass", set("end_effector/mass", XmlRpc::XmlRpcValue(0.0)), "end_effector/mass"},
      {"inertia not positive definite", set("end_effector/inertia/xy", XmlRpc::XmlRpcValue(1.0)),
       "end_effector/inertia"},
      {"damping as text", set("damping/rot_z", XmlRpc::XmlRpcValue("soft")), "damping/rot_z"},
      {"misspelt axis", set("stiffness/trans_q", XmlRpc::XmlRpcValue(100.0)), "stiffness/trans_q"},
      {"zero internal rate", set("internal_rate", XmlRpc::XmlRpcValue(0.0)), "internal_rate"},
      {"flag as a number", set("exact_force_control", XmlRpc::XmlRpcValue(3)), "exact_force_control"},
      {"sensor link off the chain", set("ft_sensor_ref_link", XmlRpc::XmlRpcValue("camera_link")),
       "ft_sensor_ref_link"},
      {"compliance link moving against the end effector", set("compliance_ref_link", XmlRpc::XmlRpcValue("upper_arm_link")),
       "compliance_ref_link"},
      {"negative PD gain", set("pd_gains/rot_y/p", XmlRpc::XmlRpcValue(-1.0)), "pd_gains/rot_y/p"},
      {"malformed URDF", set("robot_description", XmlRpc::XmlRpcValue("<robot name='x'><link name=")),
       "robot_description"},
      {"negative speed limit", set("limits/linear_velocity", XmlRpc::XmlRpcValue(-0.25)), "limits/linear_velocity"},
      {"negative torque limit", set("limits/spring_torque", XmlRpc::XmlRpcValue(-1.0)), "limits/spring_torque"},
      {"misspelt limit", set("limits/linear_speed", XmlRpc::XmlRpcValue(0.25)), "limits/linear_speed"},
      {"an empty workspace box", set("workspace/max_y", XmlRpc::XmlRpcValue(-2000.0)), "workspace/max_y"},
      {"workspace flag as a number", set("workspace/enabled", XmlRpc::XmlRpcValue(1)), "workspace/enabled"},
      {"negative posture stiffness", set("nullspace/stiffness", XmlRpc::XmlRpcValue(-1.0)), "nullspace/stiffness"},
      {"a posture of the wrong length",
       [](const std::string& ns) { ros::param::set(ns + "/nullspace/posture", std::vector<double>{0.1, 0.2, 0.3}); },
       "nullspace/posture"},
      {"tcp_offset orientation not a unit quaternion", set("tcp_offset/qw", XmlRpc::XmlRpcValue(3.0)), "tcp_offset"},
      {"misspelt tcp_offset key", set("tcp_offset/w", XmlRpc::XmlRpcValue(1.0)), "tcp_offset/w"},
      {"tcp_offset with another compliance_ref_link",
       [](const std::string& ns) {
         ros::param::set(ns + "/tcp_offset/z", 0.1);
         ros::param::set(ns + "/compliance_ref_link", std::string("sensor_link"));
       },
       "tcp_offset"},
      {"zero twist timeout", set("twist_timeout", XmlRpc::XmlRpcValue(0.0)), "twist_timeout"},
      {"a posture outside the joint limits",
       [](const std::string& ns) {
         ros::param::set(ns + "/nullspace/posture", std::vector<double>{0.0, -1.0, 1.0, -1.0, -1.5, 100.0});
       },
       "nullspace/posture"},
  };
  int index = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string ns = "/bad/case" + std::to_string(index++);
    copy_params(kExampleNs, ns);
    c.mutate(ns);
    g_log->clear();
    Cell cell("fdcc_controllers/CartesianComplianceController", ns);
    EXPECT_FALSE(cell.init());
    EXPECT_NE(g_log->find("parameter '" + c.parameter, ros::console::levels::Error), "") << g_log->all();
  }
  // A hardware without one of the configured joints.
  copy_params(kExampleNs, "/bad/hardware");
  std::vector<std::string> five(ur10_joints().begin(), ur10_joints().end() - 1);
  five.push_back("some_other_joint");
  g_log->clear();
  Cell cell("fdcc_controllers/CartesianComplianceController", "/bad/hardware", five);
  EXPECT_FALSE(cell.init());
  EXPECT_NE(g_log->find("parameter 'joints'", ros::console::levels::Error), "") << g_log->all();
  EXPECT_NE(g_log->find("wrist_3_joint", ros::console::levels::Error), "") << g_log->all();
}

/// An unknown key fails init, naming the key and the nearest known path
/// (the C struct's field name written in a YAML does nothing otherwise);
/// ignore_unknown_parameters turns it into a warning.
TEST(BadConfigurations, AnUnknownKeyFailsInitWithTheNearestPath) {
  const struct {
    const char* key;
    const char* said;
  } cases[] = {
      {"max_cartesian_velocity", "unknown parameter 'max_cartesian_velocity' (did you mean 'limits/linear_velocity'?)"},
      {"workspace_enabled", "unknown parameter 'workspace_enabled' (did you mean 'workspace/enabled'?)"},
      {"ft_sensor_timout", "unknown parameter 'ft_sensor_timout' (did you mean 'ft_sensor_timeout'?)"},
      {"cycle", "parameter 'cycle': is read only by the nodelet"},
  };
  int index = 0;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.key);
    const std::string ns = "/unknown/case" + std::to_string(index++);
    copy_params(kExampleNs, ns);
    ros::param::set(ns + "/" + c.key, c.key == std::string("cycle") ? XmlRpc::XmlRpcValue("timer") : XmlRpc::XmlRpcValue(0.1));
    g_log->clear();
    Cell cell("fdcc_controllers/CartesianComplianceController", ns);
    EXPECT_FALSE(cell.init());
    EXPECT_NE(g_log->find(c.said, ros::console::levels::Error), "") << g_log->all();
  }
  copy_params(kExampleNs, "/unknown/shared");
  ros::param::set("/unknown/shared/max_cartesian_velocity", 0.1);
  ros::param::set("/unknown/shared/ignore_unknown_parameters", true);
  g_log->clear();
  Cell cell("fdcc_controllers/CartesianComplianceController", "/unknown/shared");
  EXPECT_TRUE(cell.init()) << g_log->all();
  EXPECT_NE(g_log->find("ignoring unknown parameter 'max_cartesian_velocity' (did you mean 'limits/linear_velocity'?)",
                        ros::console::levels::Warn),
            "")
      << g_log->all();
}

TEST(BadMessages, NanInfUnknownFramesAndBadQuaternionsChangeNothing) {
  copy_params(kExampleNs, "/bad_messages");
  Cell cell("fdcc_controllers/CartesianComplianceController", "/bad_messages");
  ASSERT_TRUE(cell.init());
  ros::Publisher target = cell.nh().advertise<geometry_msgs::PoseStamped>("target_frame", 5);
  ros::Publisher wrench = cell.nh().advertise<geometry_msgs::WrenchStamped>("target_wrench", 5);
  ros::Publisher sensor = cell.nh().advertise<geometry_msgs::WrenchStamped>("ft_sensor_wrench", 5);
  cell.start();
  const std::vector<double> q0 = cell.hw().q;
  fdcc_pose p = cell.tip();
  p.position[0] = std::nan("");
  g_log->clear();
  publish_when_connected(target, pose_msg(p, "base_link"));
  p = cell.tip();
  p.position[2] += 0.05;
  publish_when_connected(target, pose_msg(p, "frame_nobody_publishes"));
  fdcc_pose not_unit = cell.tip();
  for (double& c : not_unit.orientation) c *= 1.5;
  publish_when_connected(target, pose_msg(not_unit, "base_link"));
  publish_when_connected(wrench, wrench_msg({std::numeric_limits<double>::infinity(), 0, 0}, {0, 0, 0}, ""));
  publish_when_connected(wrench, wrench_msg({10, 0, 0}, {0, 0, 0}, "some_other_frame"));
  cell.run(1.0, [&] { sensor.publish(wrench_msg({0, std::nan(""), 0}, {0, 0, 0}, "sensor_link")); });
  EXPECT_LT(max_joint_change(cell.hw().q, q0), 1e-9) << "rejected messages must not move the arm";
  for (const char* needle : {"target_frame with NaN/Inf rejected", "unknown frame 'frame_nobody_publishes'",
                             "not a unit quaternion", "target_wrench with NaN/Inf rejected",
                             "target_wrench in frame 'some_other_frame' rejected",
                             "ft_sensor_wrench with NaN/Inf rejected"}) {
    EXPECT_NE(g_log->find(needle), "") << needle << "\n" << g_log->all();
  }
  // The subscriptions work: a good target moves the arm.
  p = cell.tip();
  p.position[2] += 0.01;
  target.publish(pose_msg(p, "base_link"));
  cell.run(1.5);
  EXPECT_GT(max_joint_change(cell.hw().q, q0), 1e-3);
}

TEST(Limits, TheSpeedLimitAndTheWorkspaceBoxHoldInTheCellAndChangeLive) {
  copy_params(kExampleNs, "/limits");
  Cell cell("fdcc_controllers/CartesianComplianceController", "/limits");
  std::string compliance;
  ASSERT_TRUE(ros::param::get("/limits/compliance_ref_link", compliance));
  const fdcc_pose start = cell.link(compliance);
  // A wall 30 mm ahead of the compliance frame in +x (base frame), from the
  // parameter server.
  ros::param::set("/limits/workspace/enabled", true);
  const char* const names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    ros::param::set(std::string("/limits/workspace/min_") + names[i], start.position[i] - 0.5);
    ros::param::set(std::string("/limits/workspace/max_") + names[i], start.position[i] + (i == 0 ? 0.03 : 0.5));
  }
  ASSERT_TRUE(cell.init());
  // The speed limit arrives live, through dynamic_reconfigure.
  ros::ServiceClient set = cell.nh().serviceClient<dynamic_reconfigure::Reconfigure>("limits/set_parameters");
  ASSERT_TRUE(set.waitForExistence(ros::Duration(5.0)));
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::DoubleParameter speed;
  speed.name = "linear_velocity";
  speed.value = 0.02;
  srv.request.config.doubles.push_back(speed);
  ASSERT_TRUE(set.call(srv));
  double echoed = 0.0;
  ASSERT_TRUE(ros::param::get("/limits/limits/linear_velocity", echoed));
  EXPECT_EQ(echoed, 0.02);
  ros::Publisher target = cell.nh().advertise<geometry_msgs::PoseStamped>("target_frame", 5);
  cell.start();
  // 100 mm through the wall and 20 mm sideways along it (target_frame is
  // the end effector's pose).
  std::string ee;
  ASSERT_TRUE(ros::param::get("/limits/end_effector_link", ee));
  fdcc_pose goal = cell.link(ee);
  goal.position[0] += 0.1;
  goal.position[1] += 0.02;
  publish_when_connected(target, pose_msg(goal, "base_link"));
  double fastest = 0.0, furthest = -1e9;
  Vec3 before = position(start);
  cell.on_step = [&](const fdcc_pose&) {
    const Vec3 now = position(cell.link(compliance));
    fastest = std::max(fastest, norm(sub(now, before)) / kDt);
    furthest = std::max(furthest, now[0]);
    before = now;
  };
  cell.run(4.0);
  const double wall = start.position[0] + 0.03;
  EXPECT_LE(fastest, 0.02 * 1.01) << "tool speed (m/s)";
  EXPECT_GT(fastest, 0.015) << "the tool should move at about the limit";
  EXPECT_LE(furthest, wall + 1e-6) << "beyond the wall (m)";
  EXPECT_GT(furthest, wall - 1e-3) << "the tool should reach the wall";
  EXPECT_NEAR(cell.link(compliance).position[1], start.position[1] + 0.02, 2e-3) << "slides along the wall";
}

TEST(Teleoperation, ATwistStreamMovesTheToolAtItsSpeedAndStopsWithTheStream) {
  copy_params(kExampleNs, "/twist");
  Cell cell("fdcc_controllers/CartesianComplianceController", "/twist");
  ASSERT_TRUE(cell.init());
  ros::Publisher twist = cell.nh().advertise<geometry_msgs::TwistStamped>("target_twist", 10);
  cell.start();
  geometry_msgs::TwistStamped msg;
  msg.header.frame_id = "base_link";
  msg.twist.linear.y = 0.04;
  ASSERT_TRUE(wait_for([&] { return twist.getNumSubscribers() > 0; }, 5.0));
  // Bad messages first: they change nothing.
  g_log->clear();
  geometry_msgs::TwistStamped bad = msg;
  bad.twist.angular.x = std::nan("");
  twist.publish(bad);
  ros::Duration(0.1).sleep();
  bad = msg;
  bad.header.frame_id = "elsewhere";
  twist.publish(bad);
  ros::Duration(0.1).sleep();
  bad = msg;
  bad.twist.linear.x = 50.0;
  twist.publish(bad);
  const fdcc_pose start = cell.tip();
  cell.run(0.5);
  EXPECT_LT(norm(sub(position(cell.tip()), position(start))), 1e-6) << "rejected twists move nothing";
  for (const char* needle : {"target_twist with NaN/Inf rejected", "target_twist in frame 'elsewhere' rejected",
                             "target_twist of 50 m/s"}) {
    EXPECT_NE(g_log->find(needle, ros::console::levels::Warn), "") << needle << "\n" << g_log->all();
  }
  // 5 s of 40 mm/s along y at the control rate, then silence.
  std::vector<Vec3> tips;
  cell.run(5.0, [&] {
    twist.publish(msg);
    tips.push_back(position(cell.tip()));
  });
  const Vec3 a = tips[tips.size() - 126], b = tips.back();
  const double speed = (b[1] - a[1]) / 1.0;
  EXPECT_NEAR(speed, 0.04, 0.02 * 0.04) << "tool speed over the last second (m/s)";
  EXPECT_LT(std::abs(b[0] - a[0]) + std::abs(b[2] - a[2]), 1e-3) << "along y only";
  cell.run(4.0);
  // The target moved for the 5 s of messages and at most the dead-man's
  // 0.1 s more; the tool settled on it.
  const double moved = cell.tip().position[1] - start.position[1];
  EXPECT_GT(moved, 0.04 * 4.9);
  EXPECT_LT(moved, 0.04 * (5.0 + 0.1) + 1e-3);
  const double before = cell.tip().position[1];
  cell.run(0.5);
  EXPECT_NEAR(cell.tip().position[1], before, 2e-4) << "stopped";
}

TEST(ToolOffset, TargetFrameAndCurrentPoseAreTheToolPoint) {
  copy_params(kExampleNs, "/tool_offset");
  ros::param::set("/tool_offset/tcp_offset/z", 0.1);
  Cell cell("fdcc_controllers/CartesianComplianceController", "/tool_offset");
  ASSERT_TRUE(cell.init());
  ros::Publisher target = cell.nh().advertise<geometry_msgs::PoseStamped>("target_frame", 5);
  geometry_msgs::PoseStamped current;
  bool got = false;
  ros::Subscriber pose_sub = cell.nh().subscribe<geometry_msgs::PoseStamped>(
      "current_pose", 5, [&](const geometry_msgs::PoseStamped::ConstPtr& m) {
        current = *m;
        got = true;
      });
  cell.start();
  // The tool point: 100 mm along the tcp's z axis.
  auto tool_point = [&] {
    const fdcc_pose tcp = cell.tip();
    const Vec3 z = axis(tcp, 2);
    return Vec3{tcp.position[0] + 0.1 * z[0], tcp.position[1] + 0.1 * z[1], tcp.position[2] + 0.1 * z[2]};
  };
  cell.run(0.5);
  ASSERT_TRUE(wait_for([&] { return got; }, 5.0));
  const Vec3 published = {current.pose.position.x, current.pose.position.y, current.pose.position.z};
  EXPECT_LT(norm(sub(published, tool_point())), 1e-6) << "current_pose is the tool point";
  fdcc_pose goal = cell.tip();
  const Vec3 p = tool_point();
  goal.position[0] = p[0] + 0.03;
  goal.position[1] = p[1];
  goal.position[2] = p[2];
  publish_when_connected(target, pose_msg(goal, "base_link"));
  cell.run(4.0);
  EXPECT_LT(norm(sub(tool_point(), position(goal))), 1e-3) << "the tool point reached target_frame";
}

TEST(Posture, BadPostureMessagesAreRejectedWithAReason) {
  copy_params(kExampleNs, "/posture");
  Cell cell("fdcc_controllers/CartesianComplianceController", "/posture");
  ASSERT_TRUE(cell.init());
  ros::Publisher posture = cell.nh().advertise<std_msgs::Float64MultiArray>("posture", 5);
  cell.start();
  const std::vector<double> q0 = cell.hw().q;
  g_log->clear();
  std_msgs::Float64MultiArray three;
  three.data = {0.1, 0.2, 0.3};
  // Apart, so that the subscriber's queue of 3 drops none.
  publish_when_connected(posture, three);
  ros::Duration(0.1).sleep();
  std_msgs::Float64MultiArray outside;
  outside.data = q0;
  outside.data[2] = 100.0;
  posture.publish(outside);
  ros::Duration(0.1).sleep();
  std_msgs::Float64MultiArray good;
  good.data = q0;
  posture.publish(good);
  ros::Duration(0.1).sleep();
  std_msgs::Float64MultiArray clear;
  posture.publish(clear);
  cell.run(1.5);
  EXPECT_NE(g_log->find("posture with 3 values rejected", ros::console::levels::Warn), "") << g_log->all();
  EXPECT_NE(g_log->find("elbow_joint", ros::console::levels::Warn), "") << "names the joint\n" << g_log->all();
  // After the warnings' 1 s throttle: NaN.
  g_log->clear();
  std_msgs::Float64MultiArray nan;
  nan.data = q0;
  nan.data[0] = std::nan("");
  posture.publish(nan);
  cell.run(0.5);
  EXPECT_NE(g_log->find("posture rejected", ros::console::levels::Warn), "") << g_log->all();
  EXPECT_LT(max_joint_change(cell.hw().q, q0), 1e-9) << "a posture on a six-joint arm moves nothing";
}

TEST(Compatibility, AnFziYamlWorksWithOnlyTheTypeChanged) {
  const std::string ns = "/fzi_cartesian_compliance_controller";
  std::string type;
  ASSERT_TRUE(ros::param::get(ns + "/type", type));
  g_log->clear();
  Cell cell(type, ns);
  ASSERT_TRUE(cell.init()) << g_log->all();
  EXPECT_EQ(g_log->find("unknown parameter"), "") << "every FZI key is understood";
  ros::Publisher pub = cell.nh().advertise<geometry_msgs::PoseStamped>("target_frame", 1);
  // FZI's target_frame is for end_effector_link (tool0 here).
  const fdcc_pose start = cell.link("tool0");
  fdcc_pose target = start;
  target.position[1] += 0.02;
  cell.start();
  publish_when_connected(pub, pose_msg(target, "base_link"));
  cell.run(5.0);
  EXPECT_LT(norm(sub(position(cell.link("tool0")), position(target))), 1e-3);
}

TEST(Reconfigure, StiffnessChangesLiveAndInvalidValuesAreRejected) {
  copy_params(kExampleNs, "/reconfigure");
  Cell cell("fdcc_controllers/CartesianComplianceController", "/reconfigure");
  ASSERT_TRUE(cell.init());
  ros::Publisher sensor = cell.nh().advertise<geometry_msgs::WrenchStamped>("ft_sensor_wrench", 10);
  ros::ServiceClient set = cell.nh().serviceClient<dynamic_reconfigure::Reconfigure>("stiffness/set_parameters");
  ASSERT_TRUE(set.waitForExistence(ros::Duration(5.0)));
  dynamic_reconfigure::Reconfigure srv;
  for (const char* axis : {"trans_x", "trans_y", "trans_z"}) {
    dynamic_reconfigure::DoubleParameter d;
    d.name = axis;
    d.value = 1000.0;
    srv.request.config.doubles.push_back(d);
  }
  ASSERT_TRUE(set.call(srv));
  double stiffness = 0.0;
  ASSERT_TRUE(ros::param::get("/reconfigure/stiffness/trans_z", stiffness));
  EXPECT_EQ(stiffness, 1000.0) << "the parameter server follows";
  dynamic_reconfigure::Reconfigure bad;
  dynamic_reconfigure::DoubleParameter negative;
  negative.name = "trans_x";
  negative.value = -1.0;
  bad.request.config.doubles.push_back(negative);
  ASSERT_TRUE(set.call(bad));
  ASSERT_FALSE(bad.response.config.doubles.empty());
  for (const auto& d : bad.response.config.doubles) {
    if (d.name == "trans_x") {
      EXPECT_EQ(d.value, 1000.0) << "rejected value not applied";
    }
  }
  const fdcc_pose start = cell.tip();
  cell.start();
  const Vec3 push_dir = axis(cell.link("sensor_link"), 2);
  ASSERT_TRUE(wait_for([&] { return sensor.getNumSubscribers() > 0; }, 5.0));
  cell.run(4.0, [&] { sensor.publish(wrench_msg({0, 0, 10.0}, {0, 0, 0}, "sensor_link")); });
  EXPECT_NEAR(dot(sub(position(cell.tip()), position(start)), push_dir), 10.0 / 1000.0, 0.3e-3);
}

/// Every live row of the table is served by the dynamic_reconfigure server
/// of its group (the namespace itself for a top-level row), flags as bools
/// and counts as ints; a force controller's stiffness is the engine's and
/// has no server.
TEST(Reconfigure, EveryLiveRowIsServedFlagsAndCountsToo) {
  copy_params(kExampleNs, "/reconfigure_all");
  Cell cell("fdcc_controllers/CartesianComplianceController", "/reconfigure_all");
  ASSERT_TRUE(cell.init()) << g_log->all();
  for (const fdcc::ParamRow& row : fdcc::param_table()) {
    if (!row.live) continue;
    const std::size_t slash = row.path.rfind('/');
    const std::string service = slash == std::string::npos ? "set_parameters" : row.path.substr(0, slash) + "/set_parameters";
    EXPECT_TRUE(ros::service::waitForService(cell.nh().resolveName(service), ros::Duration(2.0))) << row.path;
  }
  auto call = [&](const std::string& service, dynamic_reconfigure::Reconfigure& srv) {
    ros::ServiceClient set = cell.nh().serviceClient<dynamic_reconfigure::Reconfigure>(service);
    return set.call(srv);
  };
  dynamic_reconfigure::Reconfigure stabilizer;
  dynamic_reconfigure::BoolParameter off;
  off.name = "enabled";
  off.value = false;
  stabilizer.request.config.bools.push_back(off);
  ASSERT_TRUE(call("stabilizer/set_parameters", stabilizer));
  bool enabled = true;
  ASSERT_TRUE(ros::param::get("/reconfigure_all/stabilizer/enabled", enabled));
  EXPECT_FALSE(enabled) << "a flag changes live and the parameter server follows";
  dynamic_reconfigure::Reconfigure solver;
  dynamic_reconfigure::IntParameter three;
  three.name = "iterations";
  three.value = 3;
  solver.request.config.ints.push_back(three);
  ASSERT_TRUE(call("solver/set_parameters", solver));
  int iterations = 0;
  ASSERT_TRUE(ros::param::get("/reconfigure_all/solver/iterations", iterations));
  EXPECT_EQ(iterations, 3);
  dynamic_reconfigure::Reconfigure top;
  dynamic_reconfigure::DoubleParameter timeout;
  timeout.name = "twist_timeout";
  timeout.value = -1.0;  // below its range: rejected, the old value stays
  top.request.config.doubles.push_back(timeout);
  ASSERT_TRUE(call("set_parameters", top));
  double twist_timeout = -1.0;
  ASSERT_TRUE(ros::param::get("/reconfigure_all/twist_timeout", twist_timeout));
  EXPECT_GT(twist_timeout, 0.0);

  copy_params("/cartesian_force_controller", "/reconfigure_force");
  Cell force("fdcc_controllers/CartesianForceController", "/reconfigure_force");
  ASSERT_TRUE(force.init()) << g_log->all();
  EXPECT_TRUE(ros::service::waitForService("/reconfigure_force/damping/set_parameters", ros::Duration(2.0)));
  EXPECT_FALSE(ros::service::exists("/reconfigure_force/stiffness/set_parameters", false))
      << "a force controller's stiffness is the engine's zero";
}

TEST(RealTime, TheAllocationCounterSeesCppAndRustAllocations) {
  std::string urdf;
  ros::param::get("/robot_description", urdf);
  const fdcc::Model model = fdcc::Model::from_urdf(urdf, "base_link", "tcp");
  const std::vector<double> q = ur10_start();
  g_allocations = 0;
  t_counting = true;
  std::vector<double> v(1000, 1.0);
  t_counting = false;
  EXPECT_GE(g_allocations.load(), 1) << "C++ new";
  g_allocations = 0;
  t_counting = true;
  const fdcc_pose pose = model.link_pose("sensor_link", q);  // allocates a workspace inside libfdcc
  t_counting = false;
  EXPECT_GE(g_allocations.load(), 1) << "Rust's allocator";
  EXPECT_TRUE(std::isfinite(pose.position[0] + v[0]));
}

TEST(RealTime, UpdateNeverAllocates) {
  for (const std::string type :
       {"fdcc_controllers/CartesianComplianceController", "fdcc_controllers/VelocityCartesianForceController"}) {
    SCOPED_TRACE(type);
    const std::string ns = type.find("Force") != std::string::npos ? "/rt/force" : "/rt/compliance";
    copy_params(type.find("Force") != std::string::npos ? "/cartesian_force_controller" : kExampleNs, ns);
    Cell cell(type, ns);
    ASSERT_TRUE(cell.init());
    ros::Publisher target = cell.nh().advertise<geometry_msgs::PoseStamped>("target_frame", 5);
    ros::Publisher wrench = cell.nh().advertise<geometry_msgs::WrenchStamped>("target_wrench", 5);
    ros::Publisher sensor = cell.nh().advertise<geometry_msgs::WrenchStamped>("ft_sensor_wrench", 5);
    ros::Publisher twist = cell.nh().advertise<geometry_msgs::TwistStamped>("target_twist", 5);
    ros::Publisher posture = cell.nh().advertise<std_msgs::Float64MultiArray>("posture", 5);
    ros::ServiceClient reconfigure =
        cell.nh().serviceClient<dynamic_reconfigure::Reconfigure>("damping/set_parameters");
    ros::ServiceClient taring = cell.nh().serviceClient<std_srvs::Trigger>("signal_taring");
    ASSERT_TRUE(reconfigure.waitForExistence(ros::Duration(5.0)));
    ASSERT_TRUE(taring.waitForExistence(ros::Duration(5.0)));
    const std::vector<double> q0 = cell.hw().q;
    cell.start();
    cell.count_allocations = true;
    g_allocations = 0;
    int cycle = 0;
    std::thread services;
    cell.run(2.0, [&] {
      ++cycle;
      sensor.publish(wrench_msg({0, 0, 2.0 + 0.01 * cycle}, {0, 0, 0}, "sensor_link"));
      if (cycle % 25 == 0) {
        fdcc_pose p = cell.tip();
        p.position[2] += 0.002;
        target.publish(pose_msg(p, "base_link"));
        wrench.publish(wrench_msg({1.0, 0, 0}, {0, 0, 0}, ""));
        std_msgs::Float64MultiArray rest;
        rest.data = q0;
        posture.publish(rest);
      }
      if (cycle > 100 && cycle < 140) {
        geometry_msgs::TwistStamped t;
        t.twist.linear.z = 0.01;
        twist.publish(t);
      }
      if (cycle == 60) {
        // New parameters and a taring request arrive while update() runs.
        services = std::thread([&] {
          dynamic_reconfigure::Reconfigure srv;
          dynamic_reconfigure::DoubleParameter d;
          d.name = "trans_x";
          d.value = 250.0;
          srv.request.config.doubles.push_back(d);
          reconfigure.call(srv);
          std_srvs::Trigger tare;
          taring.call(tare);
        });
      }
      if (cycle == 150) cell.next_period(0.0);  // the failure path: held command
    });
    services.join();
    cell.count_allocations = false;
    EXPECT_EQ(g_allocations.load(), 0) << "heap allocations inside update()";
    EXPECT_GT(max_joint_change(cell.hw().q, q0), 1e-3) << "the inputs reached the controller";
  }
}

TEST(Faults, EachHasItsDocumentedReaction) {
  copy_params(kExampleNs, "/faults");
  // The joint limits' clamp is what is shown here: without the example's
  // first-run Cartesian caps, which would hold the tool below it.
  for (const char* cap : {"linear_velocity", "angular_velocity", "spring_force", "spring_torque"}) {
    ros::param::set(std::string("/faults/limits/") + cap, 0.0);
  }
  Cell cell("fdcc_controllers/CartesianComplianceController", "/faults");
  ASSERT_TRUE(cell.init());
  ros::Publisher sensor = cell.nh().advertise<geometry_msgs::WrenchStamped>("ft_sensor_wrench", 5);
  ros::Publisher target = cell.nh().advertise<geometry_msgs::PoseStamped>("target_frame", 5);
  ASSERT_TRUE(wait_for([&] { return sensor.getNumSubscribers() > 0 && target.getNumSubscribers() > 0; }, 5.0));
  const std::vector<double> vmax = {2.0944, 2.0944, 3.1416, 3.1416, 3.1416, 3.1416};  // robots/ur10.urdf
  std::vector<double> last_cmd = cell.hw().position_cmd;
  double worst_ratio = 0.0;  // largest per-cycle command step / (vmax dt)
  auto watch = [&] {
    for (std::size_t j = 0; j < vmax.size(); ++j) {
      worst_ratio = std::max(worst_ratio, std::abs(cell.hw().position_cmd[j] - last_cmd[j]) / (vmax[j] * kDt));
    }
    last_cmd = cell.hw().position_cmd;
  };
  cell.start();
  const fdcc_pose home = cell.tip();

  // A 10 kN spike for one cycle: clamped by the joint velocity limits, then back.
  int cycle = 0;
  cell.run(3.0, [&] {
    watch();
    const double f = ++cycle == 5 ? 10000.0 : 0.0;
    sensor.publish(wrench_msg({0, 0, f}, {0, 0, 0}, "sensor_link"));
  });
  EXPECT_LE(worst_ratio, 1.0 + 1e-9) << "joint speed limit respected during the spike";
  EXPECT_GT(worst_ratio, 0.5) << "the spike did reach the controller";
  EXPECT_LT(norm(sub(position(cell.tip()), position(home))), 1e-3) << "back at the target after the spike";

  // Periods of 0 s and 10 s are rejected: the command holds exactly.
  g_log->clear();
  for (double period : {0.0, 10.0}) {
    const std::vector<double> held = cell.hw().position_cmd;
    cell.next_period(period);
    cell.run(kDt);
    EXPECT_EQ(cell.hw().position_cmd, held) << "period " << period;
  }
  EXPECT_TRUE(wait_for([] { return !g_log->find("control cycles failed").empty(); }, 4.0)) << g_log->all();

  // A target 1 m away: approached at the joint speed limits, never faster.
  worst_ratio = 0.0;
  last_cmd = cell.hw().position_cmd;
  fdcc_pose far = home;
  far.position[0] -= 1.0;
  target.publish(pose_msg(far, "base_link"));
  cell.run(1.0, watch);
  EXPECT_LE(worst_ratio, 1.0 + 1e-9);
  EXPECT_GT(norm(sub(position(cell.tip()), position(home))), 0.05) << "it does move towards the target";
  target.publish(pose_msg(home, "base_link"));
  cell.run(4.0);

  // The measured joints jump (protective stop, arm moved by hand): the
  // controller re-syncs to them instead of pulling the arm back.
  cell.hw().q[0] += 0.3;
  cell.hw().position_cmd = cell.hw().q;
  const double moved_to = cell.hw().q[0];
  cell.run(0.5);
  EXPECT_NEAR(cell.hw().position_cmd[0], moved_to, 1e-3);
  EXPECT_NEAR(cell.hw().q[0], moved_to, 1e-3);

  // An invalid parameter set mid-run is rejected; the old one stays.
  ros::ServiceClient inertia =
      cell.nh().serviceClient<dynamic_reconfigure::Reconfigure>("end_effector/inertia/set_parameters");
  ASSERT_TRUE(inertia.waitForExistence(ros::Duration(5.0)));
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::DoubleParameter xy;
  xy.name = "xy";
  xy.value = 0.5;  // |xy| > xx: not positive definite
  srv.request.config.doubles.push_back(xy);
  ASSERT_TRUE(inertia.call(srv));
  for (const auto& d : srv.response.config.doubles) {
    if (d.name == "xy") {
      EXPECT_EQ(d.value, 0.0);
    }
  }
  EXPECT_TRUE(wait_for([] { return !g_log->find("reconfiguration rejected").empty(); }, 2.0));
}

TEST(Faults, AMeasuredJointFarOutOfItsLimitsHoldsTheCommandAndNamesTheJoint) {
  // An encoder glitch: shoulder_lift_joint reads 7 rad (its limits are
  // +-2 pi, the tolerance 0.1 rad). The old controller re-synced to it and
  // clamped: a jump of radians in one cycle.
  copy_params(kExampleNs, "/glitch");
  Cell cell("fdcc_controllers/CartesianComplianceController", "/glitch");
  ASSERT_TRUE(cell.init());
  ros::Publisher target = cell.nh().advertise<geometry_msgs::PoseStamped>("target_frame", 5);
  ASSERT_TRUE(wait_for([&] { return target.getNumSubscribers() > 0; }, 5.0));
  cell.start();
  fdcc_pose goal = cell.tip();
  goal.position[2] += 0.05;
  target.publish(pose_msg(goal, "base_link"));
  cell.run(0.5);  // moving towards the goal
  g_log->clear();
  const std::vector<double> held = cell.hw().position_cmd;
  const double truth = cell.hw().q[1];
  for (double glitch : {7.0, 1e308, -20.0}) {
    cell.run(0.3, [&] { cell.hw().q[1] = glitch; });
    EXPECT_EQ(cell.hw().position_cmd, held) << "the command holds while joint 1 reads " << glitch;
  }
  cell.hw().q[1] = truth;
  EXPECT_TRUE(wait_for([] { return !g_log->find("joint `shoulder_lift_joint`").empty(); }, 3.0)) << g_log->all();
  const std::string warning = g_log->find("joint `shoulder_lift_joint`");
  EXPECT_NE(warning.find("is at 7 rad"), std::string::npos) << warning;
  EXPECT_NE(warning.find("outside its limits"), std::string::npos) << warning;
  // Sane again: control carries on from the held command, within the speed
  // limits, and reaches the goal.
  const std::vector<double> vmax = {2.0944, 2.0944, 3.1416, 3.1416, 3.1416, 3.1416};  // robots/ur10.urdf
  std::vector<double> last = cell.hw().position_cmd;
  double worst = 0.0;
  cell.run(4.0, [&] {
    for (std::size_t j = 0; j < vmax.size(); ++j) {
      worst = std::max(worst, std::abs(cell.hw().position_cmd[j] - last[j]) / (vmax[j] * kDt));
    }
    last = cell.hw().position_cmd;
  });
  EXPECT_LE(worst, 1.0 + 1e-9);
  EXPECT_LT(norm(sub(position(cell.tip()), position(goal))), 2e-3);
  EXPECT_TRUE(wait_for([] { return !g_log->find("within their limits again", ros::console::levels::Info).empty(); },
                       3.0))
      << g_log->all();
  EXPECT_EQ(g_log->find("control cycles failed"), "") << "measurement rejections are reported by joint only";
}

TEST(Faults, AJointOutOfItsLimitsAtStartWritesNoCommandUntilItIsSane) {
  copy_params(kExampleNs, "/glitch_at_start");
  Cell cell("fdcc_controllers/CartesianComplianceController", "/glitch_at_start");
  ASSERT_TRUE(cell.init());
  const std::vector<double> before = cell.hw().position_cmd;
  const double truth = cell.hw().q[2];
  cell.hw().q[2] = 9.0;  // elbow_joint, limits +-pi
  cell.start();
  cell.run(0.3, [&] { cell.hw().q[2] = 9.0; });
  EXPECT_EQ(cell.hw().position_cmd, before) << "nothing written: the hardware holds";
  cell.hw().q[2] = truth;
  cell.run(0.3);
  EXPECT_LT(max_joint_change(cell.hw().position_cmd, before), 1e-3) << "it starts where the arm is";
  EXPECT_NE(g_log->find("joint `elbow_joint`"), "") << g_log->all();
}

int main(int argc, char** argv) {
  // A hang shows its stacks before rostest's time limit (400 s; the run
  // takes two to three minutes).
  std::unique_ptr<LogCapture> log;  // (made once ROS is up, as appenders are)
  return run_controller_tests(
      argc, argv, "controller_host_test", 360.0, g_loader,
      [&] {
        log = std::make_unique<LogCapture>();
        g_log = log.get();
      },
      [&] {
        g_log = nullptr;
        log.reset();
      });
}
