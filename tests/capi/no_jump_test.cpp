// The no-jump rule through the C ABI (issue "Never a jump at the joint
// limits"): random sequences of every controller call, with measured joints
// that are ideal, lagging, jumping (protective stops), far out of their
// limits or not finite, random targets up to metres away, parameter changes,
// resets and set states anywhere (some beyond the limits), and periods good
// and bad. On every accepted update each joint command must keep the rule
// of fdcc_controller_update; every rejected call must leave the command as
// it was. The rule is restated here from the joint limits the ABI reports
// and the parameters in force, not from the engine's code.
#include <fdcc/fdcc.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Limits {
  double lower, upper, velocity, acceleration;
};

// The rule, from the last accepted command.
class NoJump {
 public:
  NoJump(fdcc_controller* c, std::vector<Limits> limits) : ctrl_(c), lim_(std::move(limits)) { restart(); }

  // After an accepted reset or set state: the new reference.
  void restart() {
    const size_t n = lim_.size();
    q_.assign(n, 0.0);
    qd_.assign(n, 0.0);
    EXPECT_EQ(fdcc_controller_command(ctrl_, q_.data(), qd_.data(), n), FDCC_OK);
    rate_ = qd_;
    last_period_ = 0.0;
  }

  // The update that just returned FDCC_OK with these inputs; "" if it kept
  // the rule, else what broke.
  std::string check(const std::vector<double>& measured, double period) {
    const size_t n = lim_.size();
    std::vector<double> q(n), qd(n);
    EXPECT_EQ(fdcc_controller_command(ctrl_, q.data(), qd.data(), n), FDCC_OK);
    fdcc_params p;
    EXPECT_EQ(fdcc_controller_get_params(ctrl_, &p), FDCC_OK);
    if (q == measured && std::all_of(qd.begin(), qd.end(), [](double v) { return v == 0.0; })) {
      ++resyncs;
      restart();
      return "";
    }
    const double steps = p.solver_iterations > 0 ? p.solver_iterations
                                                 : std::max(1.0, std::round(period * p.internal_rate));
    const double step = period / steps;
    char why[512];
    for (size_t i = 0; i < n; ++i) {
      const double vmax = std::min(lim_[i].velocity, p.max_joint_velocity);
      const double amax = std::min(lim_[i].acceleration, p.max_joint_acceleration);
      const double moved = q[i] - q_[i];
      const double rounding = 8.0 * 2.220446049250313e-16 * (std::abs(q[i]) + 1.0) / period;
      const double rate = moved / period;
      const double span = 0.5 * (period + last_period_ + step);
      auto fail = [&](const char* what) {
        std::snprintf(why, sizeof why,
                      "joint %zu %s: command %.17g -> %.17g, velocity %.17g -> %.17g, rate %.17g -> %.17g, "
                      "period %g, v_max %g, a_max %g",
                      i, what, q_[i], q[i], qd_[i], qd[i], rate_[i], rate, period, vmax, amax);
        return std::string(why);
      };
      if (!std::isfinite(q[i]) || !std::isfinite(qd[i])) return fail("not finite");
      if (std::abs(moved) > vmax * period * (1 + 1e-9) + 1e-12) return fail("moved faster than v_max");
      if (std::abs(qd[i]) > vmax * (1 + 1e-12)) return fail("velocity above v_max");
      if (std::abs(qd[i] - qd_[i]) > amax * period * (1 + 1e-9) + 1e-12 + rounding) {
        return fail("velocity changed faster than a_max");
      }
      if (std::abs(rate - rate_[i]) > amax * span * (1 + 1e-9) + 1e-12 + 2 * rounding) {
        return fail("position command accelerated faster than a_max");
      }
      if (q[i] > std::max(lim_[i].upper, q_[i]) || q[i] < std::min(lim_[i].lower, q_[i])) {
        return fail("moved further outside its position limits");
      }
      rate_[i] = rate;
    }
    q_ = q;
    qd_ = qd;
    last_period_ = period;
    ++checked;
    return "";
  }

  long checked = 0, resyncs = 0;

 private:
  fdcc_controller* ctrl_;
  std::vector<Limits> lim_;
  std::vector<double> q_, qd_, rate_;
  double last_period_ = 0.0;
};

struct Robot {
  std::string file, base, tip, sensor;
};

std::vector<double> command_of(fdcc_controller* c, size_t n, std::vector<double>* qd = nullptr) {
  std::vector<double> q(n), v(n);
  EXPECT_EQ(fdcc_controller_command(c, q.data(), v.data(), n), FDCC_OK);
  if (qd) *qd = v;
  return q;
}

TEST(NoJump, RandomCallSequencesKeepTheRuleOnEveryAcceptedUpdate) {
  const std::string robots = FDCC_ROBOTS_DIR;
  const std::vector<Robot> all = {{robots + "/kr16.urdf", "base_link", "tcp", "sensor_link"},
                                  {robots + "/ur10.urdf", "base_link", "tcp", "sensor_link"},
                                  {robots + "/lwa4p.urdf", "base_link", "tcp", "sensor_link"},
                                  {std::string(FDCC_TESTS_DIR) + "/urdf/arm7.urdf", "base_link", "tcp", "sensor_link"},
                                  {std::string(FDCC_TESTS_DIR) + "/urdf/tricky.urdf", "base_link", "tool", "tool"}};
  std::mt19937_64 rng(20261215);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto chance = [&](double p) { return uniform(0.0, 1.0) < p; };
  long calls = 0, updates = 0, rejected_measurements = 0, braked = 0, kept = 0, resyncs = 0;
  const int sequences = 200, calls_per_sequence = 1000;
  for (int s = 0; s < sequences; ++s) {
    const Robot& r = all[s % all.size()];
    fdcc_model* model = nullptr;
    ASSERT_EQ(fdcc_model_from_urdf(read(r.file).c_str(), r.base.c_str(), r.tip.c_str(), &model), FDCC_OK)
        << fdcc_last_error();
    size_t n = 0;
    ASSERT_EQ(fdcc_model_dof(model, &n), FDCC_OK);
    std::vector<Limits> lim(n);
    for (size_t i = 0; i < n; ++i) {
      ASSERT_EQ(fdcc_model_joint_limits(model, i, &lim[i].lower, &lim[i].upper, &lim[i].velocity, &lim[i].acceleration),
                FDCC_OK);
    }
    fdcc_params p = fdcc_params_default();
    const double accelerations[] = {kInf, 5.0, 40.0, uniform(0.5, 100.0)};
    p.max_joint_acceleration = accelerations[s % 4];
    fdcc_controller* ctrl = nullptr;
    ASSERT_EQ(fdcc_controller_new(model, r.tip.c_str(), r.sensor.c_str(), &p, &ctrl), FDCC_OK) << fdcc_last_error();
    // A start anywhere inside the limits or just past them.
    auto random_q = [&](double beyond) {
      std::vector<double> q(n);
      for (size_t i = 0; i < n; ++i) {
        const bool limited = std::isfinite(lim[i].lower);
        const double lo = limited ? lim[i].lower : -3.0, hi = limited ? lim[i].upper : 3.0;
        q[i] = uniform(lo - (limited ? beyond : 0.0), hi + (limited ? beyond : 0.0));
      }
      return q;
    };
    ASSERT_EQ(fdcc_controller_reset(ctrl, random_q(0.09).data(), n), FDCC_OK) << fdcc_last_error();
    NoJump rule(ctrl, lim);
    fdcc_state start{};
    ASSERT_EQ(fdcc_controller_state(ctrl, &start), FDCC_OK);
    std::vector<double> previous = command_of(ctrl, n);
    for (int k = 0; k < calls_per_sequence; ++k, ++calls) {
      std::vector<double> before_qd;
      const std::vector<double> before = command_of(ctrl, n, &before_qd);
      const double pick = uniform(0.0, 1.0);
      fdcc_status status = FDCC_OK;
      bool was_update = false, restart = false;
      std::vector<double> measured = before;
      double period = 0.008;
      if (pick < 0.6) {
        // update
        was_update = true;
        const double m = uniform(0.0, 1.0);
        if (m < 0.1) {
          for (double& v : measured) v += uniform(-0.05, 0.05);  // noise, lag
        } else if (m < 0.15) {
          measured = previous;  // a cycle behind
        } else if (m < 0.18) {
          measured[rng() % n] += uniform(-0.5, 0.5);  // a protective stop, a jog
        } else if (m < 0.26) {
          const double absurd[] = {7.0, -7.0, 1e308, -1e308, kNaN, kInf, -kInf, 50.0};
          measured[rng() % n] = absurd[rng() % 8];
        }
        const double periods[] = {0.008, 0.012, 0.001, 0.002, uniform(1e-5, 0.1), uniform(0.0005, 0.02),
                                  0.0, -0.01, 10.0, kNaN};
        period = periods[rng() % 10 < 8 ? rng() % 6 : 6 + rng() % 4];
        const double f = chance(0.05) ? 1e4 : 20.0;
        const fdcc_wrench w = {{uniform(-f, f), uniform(-f, f), uniform(-f, f)}, {uniform(-2, 2), uniform(-2, 2), 0.0}};
        std::vector<double> q_cmd(n, -1.0), qd_cmd(n, -1.0);
        status = fdcc_controller_update(ctrl, measured.data(), n, &w, period, q_cmd.data(), qd_cmd.data());
        ++updates;
        bool plausible = true;
        for (size_t i = 0; i < n; ++i) {
          const double tol = p.joint_limit_tolerance;
          plausible = plausible && std::isfinite(measured[i]) && measured[i] >= lim[i].lower - tol &&
                      measured[i] <= lim[i].upper + tol;
        }
        if (!plausible) {
          ASSERT_TRUE(status == FDCC_ERR_MEASUREMENT || status == FDCC_ERR_NON_FINITE)
              << "a reading that cannot be true was not rejected: " << status;
        }
        if (status == FDCC_OK) {
          const std::string broken = rule.check(measured, period);
          ASSERT_EQ(broken, "") << r.file << " sequence " << s << " call " << k;
          previous = before;
          if (std::abs(qd_cmd[0]) < std::abs(before_qd[0]) - 1e-9) ++braked;
        } else if (status == FDCC_ERR_MEASUREMENT) {
          ++rejected_measurements;
          const std::string text = fdcc_last_error();
          EXPECT_NE(text.find("joint `"), std::string::npos) << text;
          EXPECT_NE(text.find("outside its limits"), std::string::npos) << text;
        } else {
          EXPECT_TRUE(status == FDCC_ERR_NON_FINITE || status == FDCC_ERR_INVALID_PERIOD) << status << " "
                                                                                           << fdcc_last_error();
        }
      } else if (pick < 0.75) {
        fdcc_pose t = start.pose;
        const double reach = chance(0.2) ? 1.5 : 0.1;
        for (double& x : t.position) x += uniform(-reach, reach);
        status = fdcc_controller_set_target_pose(ctrl, &t);
        EXPECT_EQ(status, FDCC_OK);
      } else if (pick < 0.82) {
        const fdcc_wrench w = {{uniform(-30, 30), uniform(-30, 30), uniform(-30, 30)}, {0, 0, 0}};
        status = fdcc_controller_set_target_wrench(ctrl, &w);
      } else if (pick < 0.9) {
        fdcc_params q = p;
        const double k2 = uniform(0.0, 4000.0);
        for (int i = 0; i < 3; ++i) q.stiffness[i] = k2;
        for (int i = 3; i < 6; ++i) q.stiffness[i] = k2 / 20;
        q.sync_to_measured = chance(0.3) ? 1 : 0;
        q.exact_force_control = chance(0.5) ? 1 : 0;
        q.damping[0] = chance(0.1) ? -1.0 : q.damping[0];  // invalid: rejected
        // The posture spring and the Cartesian limits, switched at random.
        q.nullspace_stiffness = chance(0.5) ? uniform(0.0, 20.0) : 0.0;
        q.max_cartesian_velocity[0] = chance(0.3) ? uniform(0.02, 1.0) : kInf;
        q.max_cartesian_velocity[1] = chance(0.3) ? uniform(0.05, 2.0) : 0.0;
        q.max_spring_wrench[0] = chance(0.3) ? uniform(1.0, 100.0) : kInf;
        q.workspace_enabled = chance(0.3) ? 1 : 0;
        for (int i = 0; i < 3; ++i) {
          // A box around the start; the tool may be outside it.
          q.workspace_min[i] = start.pose.position[i] - uniform(0.0, 0.3);
          q.workspace_max[i] = start.pose.position[i] + uniform(0.01, 0.3);
        }
        status = fdcc_controller_set_params(ctrl, &q);
        if (status == FDCC_OK) p = q;
      } else if (pick < 0.94) {
        std::vector<double> q = random_q(chance(0.5) ? 0.09 : 0.5);
        if (chance(0.1)) q[rng() % n] = kNaN;
        status = fdcc_controller_reset(ctrl, q.data(), n);
        restart = status == FDCC_OK;
      } else if (pick < 0.97) {
        std::vector<double> q = random_q(0.05), qd(n);
        for (size_t i = 0; i < n; ++i) qd[i] = uniform(-1.0, 1.0) * std::min(lim[i].velocity, 3.0);
        status = fdcc_controller_set_state(ctrl, q.data(), qd.data(), n);
        restart = status == FDCC_OK;
      } else {
        status = fdcc_controller_tare(ctrl);
      }
      if (restart) {
        rule.restart();
        previous = command_of(ctrl, n);
      } else if (status != FDCC_OK || !was_update) {
        std::vector<double> after_qd;
        const std::vector<double> after = command_of(ctrl, n, &after_qd);
        ASSERT_EQ(after, before) << "call " << k << " status " << status << " moved the command";
        ASSERT_EQ(after_qd, before_qd);
      }
    }
    kept += rule.checked;
    resyncs += rule.resyncs;
    fdcc_controller_free(ctrl);
    fdcc_model_free(model);
  }
  std::printf("no-jump: %ld calls, %ld updates: %ld kept the rule, %ld re-synced, %ld measurements rejected\n", calls,
              updates, kept, resyncs, rejected_measurements);
  EXPECT_EQ(calls, static_cast<long>(sequences) * calls_per_sequence);
  // The sequences really reach the cases: rejections, re-syncs, braking.
  EXPECT_GT(kept, 50000);
  EXPECT_GT(resyncs, 1000);
  EXPECT_GT(rejected_measurements, 5000);
  EXPECT_GT(braked, 1000);
}

}  // namespace
