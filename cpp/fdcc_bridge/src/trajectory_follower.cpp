#include "fdcc_bridge/trajectory_follower.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fdcc_bridge {
namespace {

/// The path's grid (s): fine enough that interpolating between its poses is
/// exact to well below a micrometre at tool speeds, and at most this many
/// samples for a long trajectory.
constexpr double kGrid = 0.002;
constexpr double kMaxSamples = 100000.0;
/// The longest lag the lead makes up (s): an axis with a spring this weak
/// against its damper does not follow a target anyway.
constexpr double kMaxLeadTime = 5.0;

using Vec3 = std::array<double, 3>;

/// The rotation vector of r (row-major), angle in [0, pi].
Vec3 rotation_vector(const std::array<double, 9>& r) {
  const double c = std::clamp(0.5 * (r[0] + r[4] + r[8] - 1.0), -1.0, 1.0);
  const double angle = std::acos(c);
  const Vec3 axis_sin{r[7] - r[5], r[2] - r[6], r[3] - r[1]};  // 2 sin(angle) axis
  const double s = std::sin(angle);
  const double k = s > 1e-9 ? angle / (2.0 * s) : 0.5;  // small angles: the skew part
  return {k * axis_sin[0], k * axis_sin[1], k * axis_sin[2]};
}

/// The rotation of rotation vector v (Rodrigues), row-major.
std::array<double, 9> exp_rotation(const Vec3& v) {
  const double angle = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  std::array<double, 9> r{1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (angle < 1e-12) return r;
  const Vec3 a{v[0] / angle, v[1] / angle, v[2] / angle};
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  r = {t * a[0] * a[0] + c,        t * a[0] * a[1] - s * a[2], t * a[0] * a[2] + s * a[1],
       t * a[0] * a[1] + s * a[2], t * a[1] * a[1] + c,        t * a[1] * a[2] - s * a[0],
       t * a[0] * a[2] - s * a[1], t * a[1] * a[2] + s * a[0], t * a[2] * a[2] + c};
  return r;
}

std::array<double, 7> packed(const fdcc_pose& p) {
  return {p.position[0], p.position[1], p.position[2], p.orientation[0], p.orientation[1], p.orientation[2],
          p.orientation[3]};
}

}  // namespace

TrajectoryPlan::TrajectoryPlan(JointTrajectory joints, const fdcc::Model& model, const Frames& frames,
                               double start_time)
    : joints_(std::move(joints)), start_time_(start_time) {
  const std::size_t n = joints_.dof();
  if (n > kMaxTrajectoryJoints) {
    throw TrajectoryError(std::to_string(n) + " joints: at most " + std::to_string(kMaxTrajectoryJoints));
  }
  if (n != model.dof()) {
    throw TrajectoryError(std::to_string(n) + " joints for a chain of " + std::to_string(model.dof()));
  }
  const double duration = joints_.duration();
  const std::size_t steps =
      duration > 0.0 ? static_cast<std::size_t>(std::ceil(std::min(duration / kGrid, kMaxSamples))) : 1;
  h_ = duration > 0.0 ? duration / static_cast<double>(steps) : kGrid;
  std::vector<double> q(n);
  poses_.resize(steps + 1);
  for (std::size_t k = 0; k <= steps; ++k) {
    joints_.sample(static_cast<double>(k) * h_, q.data(), nullptr, nullptr);
    poses_[k] = packed(frames.compliance_target(Rigid{}, model.forward_kinematics(q)));
    // One sign for the quaternions, so that interpolating between two
    // neighbours takes the short way.
    if (k > 0) {
      const auto& a = poses_[k - 1];
      auto& b = poses_[k];
      if (a[3] * b[3] + a[4] * b[4] + a[5] * b[5] + a[6] * b[6] < 0.0) {
        for (int i = 3; i < 7; ++i) b[i] = -b[i];
      }
    }
  }
  // The twist at each sample: central differences (one-sided at the ends),
  // the turn as the rotation vector between the neighbours, base axes.
  twists_.resize(steps + 1);
  for (std::size_t k = 0; k <= steps; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, steps);
    const double span = static_cast<double>(b - a) * h_;
    auto& tw = twists_[k];
    if (b == a) {
      tw.fill(0.0);
      continue;
    }
    for (int i = 0; i < 3; ++i) tw[i] = (poses_[b][i] - poses_[a][i]) / span;
    const auto pose_of = [](const std::array<double, 7>& s) {
      return fdcc_pose{{s[0], s[1], s[2]}, {s[3], s[4], s[5], s[6]}};
    };
    const Rigid ra = Rigid::of(pose_of(poses_[a])), rb = Rigid::of(pose_of(poses_[b]));
    const Vec3 w = rotation_vector((rb * ra.inverse()).r);
    for (int i = 0; i < 3; ++i) tw[3 + i] = w[i] / span;
  }
}

void TrajectoryPlan::path(double t, fdcc_pose& pose, double twist[6]) const noexcept {
  const double last = static_cast<double>(poses_.size() - 1);
  const double x = std::clamp(t / h_, 0.0, last);
  const std::size_t k = std::min(static_cast<std::size_t>(x), poses_.size() - 1);
  const std::size_t k1 = std::min(k + 1, poses_.size() - 1);
  const double s = x - static_cast<double>(k);
  const auto& a = poses_[k];
  const auto& b = poses_[k1];
  for (int i = 0; i < 3; ++i) pose.position[i] = a[i] + s * (b[i] - a[i]);
  double norm = 0.0;
  for (int i = 0; i < 4; ++i) {
    pose.orientation[i] = a[3 + i] + s * (b[3 + i] - a[3 + i]);
    norm += pose.orientation[i] * pose.orientation[i];
  }
  norm = std::sqrt(norm);
  for (double& c : pose.orientation) c /= norm;
  for (int i = 0; i < 6; ++i) twist[i] = twists_[k][i] + s * (twists_[k1][i] - twists_[k][i]);
  // Before the start and after the end the point stands still.
  if (t <= 0.0 || x >= last) std::fill(twist, twist + 6, 0.0);
}

void TrajectoryFollower::bind(std::size_t n) noexcept { now_.n = std::min(n, kMaxTrajectoryJoints); }

std::uint64_t TrajectoryFollower::post(std::unique_ptr<TrajectoryPlan> plan) {
  std::lock_guard<std::mutex> lock(post_mutex_);
  // A triple buffer of plans (as Mailbox): this side writes only its own
  // slot, `back_`, whose plan the real-time side cannot hold (it holds
  // `front_` only, and gave up any other in the exchange that made it
  // ours); the old plan there is freed here, off the real-time thread.
  slots_[back_].plan = std::move(plan);
  slots_[back_].id = ++next_id_;
  const std::uint8_t previous =
      middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
  back_ = previous & kIndex;
  return next_id_;
}

void TrajectoryFollower::take_posted() noexcept {
  if ((middle_.load(std::memory_order_acquire) & kFresh) == 0) return;
  const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
  front_ = previous & kIndex;
  const TrajectoryPlan* plan = slots_[front_].plan.get();
  double time = plan->start_time();
  // Continuing a running plan: as much further as its time ran on since
  // the snapshot the new one starts from.
  if (plan_ != nullptr && now_.id == plan->replaces() && now_.state == Following::kRunning) {
    time += std::max(0.0, now_.time - plan->replaced_time());
  }
  plan_ = plan;
  now_.id = slots_[front_].id;
  now_.state = Following::kRunning;
  now_.time = time;
  now_.rate = 1.0;
  now_.elapsed = 0.0;
}

void TrajectoryFollower::stop(Following why) noexcept {
  if (now_.state == Following::kRunning || now_.state == Following::kEnded || now_.state == Following::kCancelled) {
    now_.state = why;
  }
}

void TrajectoryFollower::interrupt() noexcept { stop(Following::kInterrupted); }

void TrajectoryFollower::restart() noexcept {
  // A plan posted before the stop is as stale as a target pose: taken and
  // stopped at once, so that its goal hears of it.
  take_posted();
  stop(Following::kRestarted);
  // No command since (re)start: a goal must wait for the first update.
  now_.cycled = false;
  progress_.write(now_);  // no update may follow (a stopped controller)
}

void TrajectoryFollower::before_update(fdcc::Controller& ctrl, double period_s, const double* q_measured) noexcept {
  take_posted();
  std::copy(q_measured, q_measured + now_.n, now_.q_measured.begin());
  if (plan_ == nullptr) return;
  if (now_.state == Following::kRunning && cancel_.load(std::memory_order_relaxed) == now_.id) {
    now_.state = Following::kCancelled;
    set_target(ctrl, false);
    return;
  }
  if (now_.state != Following::kRunning && now_.state != Following::kEnded) return;
  now_.elapsed += period_s;
  if (now_.state == Following::kEnded) return;
  if (ctrl.holding()) {
    // The engine holds where the virtual model comes to rest; a target set
    // now would end that hold once the sensor is back.
    now_.state = Following::kSensorLost;
    return;
  }
  fdcc_pose point;
  double twist[6];
  plan_->path(now_.time, point, twist);
  const fdcc_state s = ctrl.state();
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i) d2 += (s.pose.position[i] - point.position[i]) * (s.pose.position[i] - point.position[i]);
  now_.distance = std::sqrt(d2);
  // Time that waits: full speed up to half the hold-back distance, then
  // slower, stopped at it.
  const double hold_back = hold_back_.load(std::memory_order_relaxed);
  now_.rate = hold_back > 0.0 ? std::clamp(2.0 * (hold_back - now_.distance) / hold_back, 0.0, 1.0) : 1.0;
  now_.time += now_.rate * period_s;
  if (now_.time >= plan_->joints().duration()) {
    now_.time = plan_->joints().duration();
    now_.state = Following::kEnded;
  }
  set_target(ctrl, now_.state == Following::kRunning);
}

void TrajectoryFollower::set_target(fdcc::Controller& ctrl, bool lead) noexcept {
  fdcc_pose pose;
  double twist[6];
  plan_->path(now_.time, pose, twist);
  fdcc_params p;
  if (lead && fdcc_controller_get_params(ctrl.get(), &p) == FDCC_OK) {
    // The spring trails a target moving at v by D v / K along each
    // compliance axis (eq. 2 against eq. 3 at rest acceleration): lead the
    // target by as much, so that the virtual tool is on the path.
    const Rigid r = Rigid::of(pose);
    Vec3 v{}, w{};
    for (int i = 0; i < 3; ++i) {
      v[i] = now_.rate * twist[i];
      w[i] = now_.rate * twist[3 + i];
    }
    Vec3 v_c = r.rotate_back(v), w_c = r.rotate_back(w);
    for (int i = 0; i < 3; ++i) {
      const auto lead_time = [&](int axis) {
        const double k = p.stiffness[axis], d = p.damping[axis];
        return k > 0.0 && std::isfinite(k) ? std::min(d / k, kMaxLeadTime) : 0.0;
      };
      v_c[i] *= lead_time(i);
      w_c[i] *= lead_time(3 + i);
    }
    const Vec3 shift = r.rotate(v_c);
    Rigid led = r;
    for (int i = 0; i < 3; ++i) led.t[i] += shift[i];
    Rigid turn;
    turn.r = exp_rotation(w_c);
    led = led * turn;  // the lead's turn about the compliance frame's own axes
    pose = led.pose();
  }
  ctrl.set_target_pose(pose);
  plan_->joints().sample(now_.time, now_.q_desired.data(), now_.qd_desired.data(), qdd_.data());
  for (std::size_t j = 0; j < now_.n; ++j) now_.qd_desired[j] *= lead ? now_.rate : 0.0;
  // The posture spring's rest posture (a redundant arm's; a joint the
  // interpolation took past a limit keeps the last one).
  ctrl.set_posture(now_.q_desired.data());
}

void TrajectoryFollower::after_update(const double* q_command, const double* qd_command) noexcept {
  now_.cycled = true;
  std::copy(q_command, q_command + now_.n, now_.q_command.begin());
  std::copy(qd_command, qd_command + now_.n, now_.qd_command.begin());
  progress_.write(now_);
}

}  // namespace fdcc_bridge
