#include "fdcc_bridge/tool_identification.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

namespace fdcc_bridge {
namespace {

using Quat = std::array<double, 4>;  // x, y, z, w
using Vec3 = std::array<double, 3>;
using Clock = std::chrono::steady_clock;

// At rest: the virtual tool slower than this over a whole window, and no
// measured joint moved more than kRestJoint in it. The spring and damper
// let the tool creep towards the target (with D/K of seconds); creeping
// this slowly its inertial forces are below a hundredth of a newton for a
// kilogram at 0.15 m, and the readings' mean is the mean orientation's:
// the window's middle.
constexpr double kRestSpeed = 2e-3;  // m/s
constexpr double kRestTurn = 2e-2;   // rad/s
constexpr double kRestJoint = 1e-2;  // rad (or m)
// How often the turning target is posted.
constexpr double kStep = 0.01;  // s
// The first window: where the tool is when the service is called.
constexpr double kGlance = 0.05;  // s

Quat multiply(const Quat& a, const Quat& b) {
  return {a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1], a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
          a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3], a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]};
}

Quat about(const Vec3& axis, double angle) {
  const double s = std::sin(angle / 2);
  return {axis[0] * s, axis[1] * s, axis[2] * s, std::cos(angle / 2)};
}

double dot(const Quat& a, const Quat& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }

/// The angle between two orientations (rad).
double apart(const Quat& a, const Quat& b) { return 2.0 * std::acos(std::min(1.0, std::abs(dot(a, b)))); }

Quat slerp(const Quat& a, Quat b, double s) {
  double c = dot(a, b);
  if (c < 0) {  // the short way
    for (double& v : b) v = -v;
    c = -c;
  }
  Quat out;
  if (c > 0.9995) {
    for (int i = 0; i < 4; ++i) out[i] = a[i] + s * (b[i] - a[i]);
  } else {
    const double th = std::acos(c);
    const double wa = std::sin((1 - s) * th) / std::sin(th), wb = std::sin(s * th) / std::sin(th);
    for (int i = 0; i < 4; ++i) out[i] = wa * a[i] + wb * b[i];
  }
  const double n = std::sqrt(dot(out, out));
  for (double& v : out) v /= n;
  return out;
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 unit(Vec3 v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (double& x : v) x /= n;
  return v;
}

/// One run: the core, what it measured, and why it stopped.
class Run {
 public:
  Run(RealtimeCore& core, const std::atomic<bool>& cancel, const ToolIdentificationSettings& s)
      : core_(core), cancel_(cancel), s_(s), starts_(core.starts()) {}

  /// A window of `seconds` of updates; false (and why) if none came.
  bool window(double seconds, ReadingAverage::Window& w) {
    const std::uint32_t ticket = core_.readings().request(seconds);
    const auto deadline = Clock::now() + std::chrono::duration<double>(seconds + 2.0);
    while (!core_.readings().take(ticket, w)) {
      if (!alive()) return false;
      if (Clock::now() > deadline) return fail("no control cycle within " + std::to_string(seconds + 2.0) + " s");
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
  }

  /// Windows until one finds the tool at rest: that one.
  bool rest(ReadingAverage::Window& w, std::size_t pose) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(s_.rest_timeout_s);
    while (window(s_.window_s, w)) {
      double moved = 0.0;
      for (std::size_t j = 0; j < w.n; ++j) moved = std::max(moved, std::abs(w.q_last[j] - w.q_first[j]));
      if (w.max_speed < kRestSpeed && w.max_turn < kRestTurn && moved < kRestJoint) return true;
      if (Clock::now() > deadline) {
        return fail("the arm did not come to rest at orientation " + std::to_string(pose) + " within " +
                    std::to_string(s_.rest_timeout_s) + " s");
      }
    }
    return false;
  }

  /// Turns the target from `from` to `to` at the settings' speed, the
  /// point held.
  bool turn(const fdcc_pose& start, const Quat& from, const Quat& to) {
    const double duration = apart(from, to) / s_.speed;
    const auto began = Clock::now();
    for (;;) {
      if (!alive()) return false;
      const double t = std::chrono::duration<double>(Clock::now() - began).count();
      const double s = duration > 0.0 ? std::min(1.0, t / duration) : 1.0;
      fdcc_pose target = start;
      const Quat q = slerp(from, to, s);
      std::copy(q.begin(), q.end(), target.orientation);
      core_.post_target_pose(target);
      if (s >= 1.0) return true;
      std::this_thread::sleep_for(std::chrono::duration<double>(kStep));
    }
  }

  bool fail(std::string why) {
    if (why_.empty()) why_ = std::move(why);
    return false;
  }
  const std::string& why() const { return why_; }
  /// Whether the sensor ended it (lost, or never reading).
  bool sensor_gone() const { return sensor_gone_; }

 private:
  bool alive() {
    if (cancel_.load()) return fail("cancelled (the controller stopped)");
    if (core_.starts() != starts_) return fail("cancelled (the controller was restarted)");
    const Health h = core_.health();
    sensor_gone_ = h.sensor_lost || h.holding || h.sensor_stale;
    if (h.sensor_lost || h.holding) return fail("the sensor was lost: the controller holds");
    if (h.sensor_stale) return fail("the sensor gives no readings");
    return true;
  }

  RealtimeCore& core_;
  const std::atomic<bool>& cancel_;
  const ToolIdentificationSettings& s_;
  std::uint64_t starts_;
  std::string why_;
  bool sensor_gone_ = false;
};

/// The orientations to measure: the start, then tilted by `angle` about
/// horizontal axes evenly around (a tilt changes what the sensor weighs;
/// a turn about the vertical does not).
std::vector<Quat> orientations(const Quat& start, const Vec3& gravity, const ToolIdentificationSettings& s) {
  const Vec3 down = unit(gravity);
  const Vec3 seed = std::abs(down[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = unit(cross(down, seed)), e2 = cross(down, e1);
  std::vector<Quat> out{start};
  const std::size_t tilted = s.poses - 1;
  for (std::size_t k = 0; k < tilted; ++k) {
    const double th = 2.0 * M_PI * static_cast<double>(k) / static_cast<double>(tilted);
    const Vec3 axis{std::cos(th) * e1[0] + std::sin(th) * e2[0], std::cos(th) * e1[1] + std::sin(th) * e2[1],
                    std::cos(th) * e1[2] + std::sin(th) * e2[2]};
    out.push_back(multiply(about(axis, s.angle), start));  // a turn in the base's axes
  }
  return out;
}

}  // namespace

ToolIdentificationOutcome identify_tool(RealtimeCore& core, const fdcc::Model& model, const std::string& sensor_link,
                                        const std::array<double, 3>& gravity,
                                        const ToolIdentificationSettings& settings, const std::atomic<bool>& cancel) {
  ToolIdentificationOutcome out;
  const auto began = Clock::now();
  const double g = std::sqrt(gravity[0] * gravity[0] + gravity[1] * gravity[1] + gravity[2] * gravity[2]);
  if (!(g > 0.0)) {
    out.why = "gravity/* is zero: there is no weight to measure";
    return out;
  }
  if (!core.health().running) {
    out.why = "the controller is not running";
    return out;
  }
  Run run(core, cancel, settings);
  // The engine turns the tool without the sensor (and is given it back on
  // every way out).
  struct Unmute {
    RealtimeCore& core;
    ~Unmute() { core.mute_sensor(false); }
  } unmute{core};
  core.mute_sensor(true);
  // Stop where the tool is, and come to rest there.
  ReadingAverage::Window w{};
  if (!run.window(kGlance, w)) {
    out.why = run.why();
    return out;
  }
  const fdcc_pose start = w.pose;
  core.post_target_pose(start);
  core.post_target_wrench(fdcc_wrench{});  // nothing pushes the tool meanwhile
  const Quat home{start.orientation[0], start.orientation[1], start.orientation[2], start.orientation[3]};
  std::vector<fdcc::ToolSample> samples;
  Quat at = home;
  bool moved = false;
  const std::vector<Quat> targets = orientations(home, gravity, settings);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    if (k > 0) {
      moved = true;
      if (!run.turn(start, at, targets[k])) break;
      at = targets[k];
    }
    if (!run.rest(w, k)) break;
    std::vector<double> q(w.n);
    for (std::size_t j = 0; j < w.n; ++j) q[j] = 0.5 * (w.q_first[j] + w.q_last[j]);
    const fdcc_pose sensor = model.link_pose(sensor_link, q);
    fdcc::ToolSample sample{};
    std::copy(sensor.orientation, sensor.orientation + 4, sample.orientation.begin());
    sample.wrench = w.wrench;
    if (settings.invert_readings) {
      for (double& v : sample.wrench) v = -v;
    }
    samples.push_back(sample);
  }
  // Back to the start, whatever happened (unless the sensor or the
  // controller is gone: then the engine's hold is the place to be).
  if (moved && !run.sensor_gone() && !cancel.load()) {
    Run back(core, cancel, settings);
    if (back.turn(start, at, home)) back.rest(w, 0);
  }
  out.samples = samples.size();
  out.seconds = std::chrono::duration<double>(Clock::now() - began).count();
  if (samples.size() < targets.size()) {
    out.why = run.why();
    return out;
  }
  try {
    out.estimate = fdcc::identify_tool(samples, gravity);
  } catch (const fdcc::Error& e) {
    out.why = e.what();
    return out;
  }
  out.ok = true;
  return out;
}

std::string tool_yaml(const fdcc_tool_estimate& e, std::size_t samples) {
  char text[512];
  std::snprintf(text, sizeof text,
                "tool: {mass: %.4f, com_x: %.5f, com_y: %.5f, com_z: %.5f}\n"
                "# from %zu orientations at rest; residual %.3f N, %.4f N m; condition %.1f\n"
                "# sensor offsets (tared away): force [%.3f, %.3f, %.3f] N, torque [%.4f, %.4f, %.4f] N m\n",
                e.mass, e.com[0], e.com[1], e.com[2], samples, e.residual_force, e.residual_torque, e.condition,
                e.force_bias[0], e.force_bias[1], e.force_bias[2], e.torque_bias[0], e.torque_bias[1],
                e.torque_bias[2]);
  return text;
}

}  // namespace fdcc_bridge
