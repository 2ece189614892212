#include "fdcc_bridge/realtime_core.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <cstdio>
#include <thread>

namespace fdcc_bridge {

void RealtimeCore::bind(fdcc::Controller* ctrl, JointOrder order, bool use_sensor) {
  ctrl_ = ctrl;
  order_ = std::move(order);
  use_sensor_ = use_sensor;
  const std::size_t n = order_.size();
  q_.assign(n, 0.0);
  q_cmd_.assign(n, 0.0);
  qd_cmd_.assign(n, 0.0);
  fault_q_.assign(n, 0.0);
  trajectory_.bind(n);
}

void RealtimeCore::watch_limits(const fdcc::Model& model, double margin) {
  lower_.assign(model.dof(), -std::numeric_limits<double>::infinity());
  upper_.assign(model.dof(), std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < model.dof(); ++j) {
    const fdcc::Model::JointLimits l = model.joint_limits(j);
    lower_[j] = l.lower + margin;
    upper_[j] = l.upper - margin;
  }
}

void RealtimeCore::post_target_pose(const fdcc_pose& pose) {
  std::lock_guard<std::mutex> lock(post_mutex_);
  target_pose_.write(pose);
}

void RealtimeCore::post_target_wrench(const fdcc_wrench& wrench) {
  std::lock_guard<std::mutex> lock(post_mutex_);
  target_wrench_.write(wrench);
}

RealtimeCore::Twist RealtimeCore::post_target_twist(const double twist[6], bool in_compliance_frame,
                                                    std::string& why) {
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(twist[i])) {
      why = "with NaN/Inf rejected";
      return Twist::kNonFinite;
    }
  }
  const double speed = std::sqrt(twist[0] * twist[0] + twist[1] * twist[1] + twist[2] * twist[2]);
  const double turn = std::sqrt(twist[3] * twist[3] + twist[4] * twist[4] + twist[5] * twist[5]);
  if (speed > FDCC_MAX_TARGET_SPEED || turn > FDCC_MAX_TARGET_TURN_RATE) {
    char text[160];
    std::snprintf(text, sizeof text, "of %g m/s, %g rad/s rejected: at most %g m/s and %g rad/s", speed, turn,
                  FDCC_MAX_TARGET_SPEED, FDCC_MAX_TARGET_TURN_RATE);
    why = text;
    return Twist::kTooFast;
  }
  TwistRequest request{};
  std::copy(twist, twist + 6, request.twist);
  request.in_compliance_frame = in_compliance_frame ? 1 : 0;
  std::lock_guard<std::mutex> lock(post_mutex_);
  twist_in_.write(request);
  return Twist::kPosted;
}

bool RealtimeCore::post_posture(const double* q_chain) {
  PostureRequest request{};
  if (q_chain != nullptr) {
    if (order_.size() > kMaxPostureJoints) return false;
    request.n = order_.size();
    std::copy(q_chain, q_chain + request.n, request.q.begin());
  }
  std::lock_guard<std::mutex> lock(post_mutex_);
  posture_in_.write(request);
  return true;
}

void RealtimeCore::post_params(const fdcc_params& params, const ExtraParams& extra) {
  std::lock_guard<std::mutex> lock(post_mutex_);
  params_in_.write(params);
  if (extra.n > 0) extra_in_.write(extra);
}

RealtimeCore::Tare RealtimeCore::tare(double timeout_s) {
  if (!running_.load()) return Tare::kNotRunning;
  if (sensor_.lost() || holding_.load()) return Tare::kLost;
  const std::uint32_t ticket = tare_requests_.fetch_add(1) + 1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (static_cast<std::int32_t>(tares_done_.load() - ticket) < 0) {
    if (std::chrono::steady_clock::now() > deadline) return Tare::kNoCycle;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return Tare::kDone;
}

fdcc_status RealtimeCore::start(const double* q) noexcept {
  order_.to_chain(q, q_.data());
  // Targets sent before the start are stale: the arm holds where it is.
  fdcc_pose ignored_pose;
  fdcc_wrench ignored_wrench;
  TwistRequest ignored_twist;
  target_pose_.read(ignored_pose);
  target_wrench_.read(ignored_wrench);
  twist_in_.read(ignored_twist);
  sensor_.restart();
  fdcc_params p;
  if (params_in_.read(p)) ctrl_->set_params(p);
  const fdcc_status status = ctrl_->reset(q_.data());
  trajectory_.restart();
  running_.store(status == FDCC_OK);
  if (status == FDCC_OK) {
    has_command_ = true;
    starts_.fetch_add(1);
  }
  note_measurement(status);
  return status;
}

void RealtimeCore::note_measurement(fdcc_status status) noexcept {
  if (status == FDCC_OK) {
    measurement_bad_.store(false, std::memory_order_relaxed);
    return;
  }
  if (status != FDCC_ERR_MEASUREMENT) return;
  measurement_bad_.store(true, std::memory_order_relaxed);
  // Hand the readings over once per episode (the reader ends it); wait-free,
  // no allocation.
  if (!fault_ready_.load(std::memory_order_acquire)) {
    std::copy(q_.begin(), q_.end(), fault_q_.begin());
    fdcc_params p;
    fault_tolerance_ = fdcc_controller_get_params(ctrl_->get(), &p) == FDCC_OK ? p.joint_limit_tolerance : 0.0;
    fault_ready_.store(true, std::memory_order_release);
  }
}

bool RealtimeCore::fault(std::vector<double>& q_chain, double& tolerance) const {
  if (!fault_ready_.load(std::memory_order_acquire)) return false;
  q_chain = fault_q_;
  tolerance = fault_tolerance_;
  return true;
}

void RealtimeCore::take_inputs() noexcept {
  fdcc_params p;
  if (params_in_.read(p)) ctrl_->set_params(p);  // validated by the poster
  ExtraParams extra;
  if (extra_in_.read(extra)) {
    for (std::size_t i = 0; i < extra.n; ++i) {
      if (ctrl_->set_param(extra.path[i], extra.value[i]) != FDCC_OK) {
        rejected_extras_.fetch_add(1, std::memory_order_relaxed);
      }
    }
  }
  fdcc_pose pose;
  // A target from elsewhere takes over from a trajectory.
  if (target_pose_.read(pose) && ctrl_->set_target_pose(pose) == FDCC_OK) trajectory_.interrupt();
  fdcc_wrench wrench;
  if (target_wrench_.read(wrench)) ctrl_->set_target_wrench(wrench);
  TwistRequest twist;
  // Each message restarts the engine's dead-man (twist_timeout).
  if (twist_in_.read(twist) && ctrl_->set_target_twist(twist.twist, twist.in_compliance_frame != 0) == FDCC_OK) {
    trajectory_.interrupt();
  }
  PostureRequest posture;
  if (posture_in_.read(posture)) {
    if (posture.n == 0) {
      ctrl_->clear_posture();
    } else {
      ctrl_->set_posture(posture.q.data());
    }
  }
}

fdcc_status RealtimeCore::update(double now_s, const double* q, double period_s, double* q_cmd,
                                 double* qd_cmd) noexcept {
  const auto began = std::chrono::steady_clock::now();
  sensor_.collect();
  const fdcc_wrench measured = use_sensor_ ? sensor_.reading(now_s) : fdcc_wrench{};
  const bool muted = muted_.load(std::memory_order_relaxed);
  if (muted != engine_muted_ && ctrl_->set_sensor_muted(muted) == FDCC_OK) engine_muted_ = muted;
  // A stale or frozen sensor is lost: the engine holds (and ignores the
  // reading) until it is back and a target arrives; told before this
  // cycle's targets, so that one arriving with the sensor back ends it.
  // (Kept only once the engine took it: a refused call, a poisoned engine,
  // is made again next cycle.)
  const bool lost = sensor_.lost();
  if (use_sensor_ && lost != sensor_lost_ && ctrl_->set_sensor_valid(!lost) == FDCC_OK) sensor_lost_ = lost;
  take_inputs();
  const std::uint32_t requested = tare_requests_.load(std::memory_order_acquire);
  order_.to_chain(q, q_.data());
  trajectory_.before_update(*ctrl_, period_s, q_.data());
  const fdcc_status status = ctrl_->update(q_.data(), measured, period_s, q_cmd_.data(), qd_cmd_.data());
  note_measurement(status);
  holding_.store(ctrl_->holding(), std::memory_order_relaxed);
  updates_.fetch_add(1, std::memory_order_relaxed);
  if (status != FDCC_OK) {
    // Two counters, not one and a share of it: a reader between two
    // increments would see the share larger than the whole.
    if (status == FDCC_ERR_MEASUREMENT) {
      measurement_rejections_.fetch_add(1, std::memory_order_relaxed);
    } else {
      last_failure_.store(status, std::memory_order_relaxed);
      failed_updates_.fetch_add(1, std::memory_order_relaxed);
    }
    ctrl_->command(q_cmd_.data(), qd_cmd_.data());
  } else {
    has_command_ = true;
    int near = -1;
    for (std::size_t j = 0; j < lower_.size() && j < q_cmd_.size(); ++j) {
      if (q_cmd_[j] < lower_[j] || q_cmd_[j] > upper_[j]) {
        near = static_cast<int>(j);
        break;
      }
    }
    near_limit_.store(near, std::memory_order_relaxed);
    if (requested != tares_done_.load(std::memory_order_relaxed)) {
      // The reading just used is the new zero.
      if (ctrl_->tare() == FDCC_OK) tares_done_.store(requested, std::memory_order_release);
    }
    const fdcc_state state = ctrl_->state();
    state_out_.write(state);
    readings_.add(measured, q_.data(), q_.size(), state.twist, state.pose, period_s);
    StabilizerSample stab{};
    if (fdcc_controller_stabilizer(ctrl_->get(), stab.scale.data(), &stab.index) == FDCC_OK) {
      stabilizer_out_.write(stab);
      stabilizer_scale_.store(*std::max_element(stab.scale.begin(), stab.scale.end()), std::memory_order_relaxed);
    }
  }
  trajectory_.after_update(q_cmd_.data(), qd_cmd_.data());
  order_.to_driver(q_cmd_.data(), q_cmd);
  order_.to_driver(qd_cmd_.data(), qd_cmd);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  const std::size_t bucket =
      std::min(kUpdateTimeBuckets - 1, static_cast<std::size_t>(took_s * 1e6 / kUpdateTimeBucketUs));
  update_times_[bucket].fetch_add(1, std::memory_order_relaxed);
  if (took_s > period_s) overruns_.fetch_add(1, std::memory_order_relaxed);
  return status;
}

void RealtimeCore::hold(double* q_cmd, double* qd_cmd) noexcept {
  ctrl_->command(q_cmd_.data(), qd_cmd_.data());
  order_.to_driver(q_cmd_.data(), q_cmd);
  order_.to_driver(qd_cmd_.data(), qd_cmd);
}

Health RealtimeCore::health() const noexcept {
  Health h{};
  h.running = running_.load();
  h.measurement_bad = measurement_bad_.load();
  h.failed_updates = failed_updates_.load();
  h.measurement_rejections = measurement_rejections_.load();
  h.last_failure = last_failure_.load();
  h.sensor_stale = sensor_.stale();
  h.sensor_frozen = sensor_.frozen();
  h.sensor_lost = sensor_.lost();
  h.holding = holding_.load();
  h.updates = updates_.load();
  h.overruns = overruns_.load();
  h.near_limit = near_limit_.load();
  h.stabilizer_scale = stabilizer_scale_.load();
  h.rejected_readings = sensor_.rejected();
  return h;
}

}  // namespace fdcc_bridge
