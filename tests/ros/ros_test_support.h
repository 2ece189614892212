// ros_test_support.h: helpers shared by the rostest programs.
#pragma once

#include <fdcc/fdcc.hpp>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/console.h>
#include <ros/ros.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace fdcc_test {

inline const std::vector<std::string>& ur10_joints() {
  static const std::vector<std::string> joints = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                                  "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  return joints;
}

/// A well-conditioned UR10 configuration (elbow bent, wrist away from singularities).
inline std::vector<double> ur10_start() { return {0.3, -1.3, 1.7, -1.9, -1.57, 0.4}; }

/// Every rosconsole message of this process, so tests can check what was said.
class LogCapture : public ros::console::LogAppender {
 public:
  LogCapture() { ros::console::register_appender(this); }
  ~LogCapture() override { ros::console::deregister_appender(this); }
  void log(ros::console::Level level, const char* str, const char*, const char*, int) override {
    std::lock_guard<std::mutex> lock(mutex_);
    lines_.emplace_back(level, str);
  }
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    lines_.clear();
  }
  /// The first message at level or above that contains needle ("" if none).
  std::string find(const std::string& needle, ros::console::Level level = ros::console::levels::Warn) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& l : lines_) {
      if (l.first >= level && l.second.find(needle) != std::string::npos) return l.second;
    }
    return "";
  }
  std::string all() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string out;
    for (const auto& l : lines_) out += l.second + "\n";
    return out;
  }

 private:
  std::mutex mutex_;
  std::vector<std::pair<ros::console::Level, std::string>> lines_;
};

/// A measured figure: printed, and written to $FDCC_MEASURED_DIR/<name>.txt
/// (the build's measured/ under ctest) where the README's commands read it.
inline void record_measurement(const std::string& name, const std::string& text) {
  std::fputs(text.c_str(), stdout);
  std::fflush(stdout);
  const char* dir = std::getenv("FDCC_MEASURED_DIR");
  if (dir == nullptr || *dir == '\0') return;
  std::filesystem::create_directories(dir);
  std::ofstream(std::string(dir) + "/" + name + ".txt") << text;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

using Vec3 = std::array<double, 3>;

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 position(const fdcc_pose& p) { return {p.position[0], p.position[1], p.position[2]}; }

/// Column c of the rotation matrix of a unit quaternion (x, y, z, w).
inline Vec3 axis(const fdcc_pose& p, int c) {
  const double x = p.orientation[0], y = p.orientation[1], z = p.orientation[2], w = p.orientation[3];
  if (c == 0) return {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
  if (c == 1) return {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)};
  return {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
}

/// A stamped pose message of p in frame.
inline geometry_msgs::PoseStamped pose_msg(const fdcc_pose& p, const std::string& frame) {
  geometry_msgs::PoseStamped m;
  m.header.frame_id = frame;
  m.header.stamp = ros::Time::now();
  m.pose.position.x = p.position[0];
  m.pose.position.y = p.position[1];
  m.pose.position.z = p.position[2];
  m.pose.orientation.x = p.orientation[0];
  m.pose.orientation.y = p.orientation[1];
  m.pose.orientation.z = p.orientation[2];
  m.pose.orientation.w = p.orientation[3];
  return m;
}

/// A stamped wrench message in frame.
inline geometry_msgs::WrenchStamped wrench_msg(const Vec3& force, const Vec3& torque, const std::string& frame) {
  geometry_msgs::WrenchStamped m;
  m.header.frame_id = frame;
  m.header.stamp = ros::Time::now();
  m.wrench.force.x = force[0];
  m.wrench.force.y = force[1];
  m.wrench.force.z = force[2];
  m.wrench.torque.x = torque[0];
  m.wrench.torque.y = torque[1];
  m.wrench.torque.z = torque[2];
  return m;
}

/// Waits (spinning elsewhere) until pred holds or timeout_s passes.
inline bool wait_for(const std::function<bool()>& pred, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

/// A hang made visible: if the test program is still running after
/// `seconds` (below rostest's time limit), every thread's stack of this
/// process and of each process whose command line contains one of
/// `others` is printed (gdb), and the program ends with status 3. rostest
/// keeps a test's output in ROS_HOME's log; tests/ros/rostest.sh prints it
/// when the test fails.
class HangWatch {
 public:
  HangWatch(double seconds, std::vector<std::string> others)
      : others_(std::move(others)), thread_([this, seconds] {
          std::unique_lock<std::mutex> lock(mutex_);
          if (done_cv_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return done_; })) return;
          std::fprintf(stderr, "\n*** still running after %g s: the stacks of this test and its peers ***\n", seconds);
          std::fflush(stderr);
          dump("self", getpid());
          for (const std::string& o : others_) {
            // "[x]yz" matches "xyz" but not the shell that runs pgrep with it.
            const std::string pattern = "[" + o.substr(0, 1) + "]" + o.substr(1);
            FILE* p = popen(("pgrep -f -- '" + pattern + "'").c_str(), "r");
            int pid = 0;
            while (p != nullptr && std::fscanf(p, "%d", &pid) == 1) dump(o, pid);
            if (p != nullptr) pclose(p);
          }
          std::fflush(stdout);
          std::_Exit(3);
        }) {}
  ~HangWatch() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    done_cv_.notify_all();
    thread_.join();
  }

 private:
  static void dump(const std::string& what, int pid) {
    std::fprintf(stderr, "\n*** %s (pid %d) ***\n", what.c_str(), pid);
    std::fflush(stderr);
    const std::string cmd = "gdb -batch -p " + std::to_string(pid) + " -ex 'thread apply all bt' 1>&2 2>/dev/null";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "(gdb failed)\n");
  }

  std::vector<std::string> others_;
  std::mutex mutex_;
  std::condition_variable done_cv_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace fdcc_test
