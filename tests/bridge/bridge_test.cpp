// The framework-neutral core under the ROS adapters (cpp/fdcc_bridge),
// without ROS: the joint order between a driver and the chain, and the
// sensor's way to the update (averaging, staleness, refused readings).
#include <fdcc_bridge/adapter_keys.h>
#include <fdcc_bridge/diagnosis.h>
#include <fdcc_bridge/frames.h>
#include <fdcc_bridge/health_report.h>
#include <fdcc_bridge/joint_order.h>
#include <fdcc_bridge/live_params.h>
#include <fdcc_bridge/mailbox.h>
#include <fdcc_bridge/param_source.h>
#include <fdcc_bridge/realtime_core.h>
#include <fdcc_bridge/sensor_input.h>
#include <gtest/gtest.h>

#include "ur10.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using fdcc_bridge::Frames;
using fdcc_bridge::Health;
using fdcc_bridge::Rigid;
using fdcc_bridge::JointOrder;
using fdcc_bridge::JointOrderError;
using fdcc_bridge::Mailbox;
using fdcc_bridge::RealtimeCore;
using fdcc_bridge::SensorInput;

fdcc_wrench force_x(double fx) {
  fdcc_wrench w{};
  w.force[0] = fx;
  return w;
}

TEST(JointOrder, MapsADriversOrderToTheChainsAndBack) {
  // A UR driver sends its joints alphabetically, the chain runs from the base.
  const std::vector<std::string> chain{"shoulder_pan", "shoulder_lift", "elbow", "wrist_1"};
  const JointOrder order({"elbow", "shoulder_lift", "shoulder_pan", "wrist_1"}, chain);
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order.chain_index(0), 2u);
  const std::array<double, 4> driver{3.0, 2.0, 1.0, 4.0};
  std::array<double, 4> in_chain{};
  order.to_chain(driver.data(), in_chain.data());
  EXPECT_EQ(in_chain, (std::array<double, 4>{1.0, 2.0, 3.0, 4.0}));
  std::array<double, 4> back{};
  order.to_driver(in_chain.data(), back.data());
  EXPECT_EQ(back, driver);
  order.to_driver(in_chain.data(), nullptr);  // a null output is skipped
}

TEST(JointOrder, SaysWhichJointIsWrong) {
  const std::vector<std::string> chain{"a", "b", "c"};
  const auto message = [&](const std::vector<std::string>& driver) {
    try {
      JointOrder order(driver, chain);
    } catch (const JointOrderError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({"a", "b", "x"}), "'x' is not on the chain");
  EXPECT_EQ(message({"a", "b"}), "misses 'c'");
  EXPECT_EQ(message({"a", "b", "c", "a"}), "names 'a' twice");
  EXPECT_EQ(message({"c", "a", "b"}), "accepted");
}

TEST(SensorInput, AnUpdateTakesTheMeanOfTheMessagesSinceTheLastOne) {
  SensorInput s;
  s.configure(0.1, true);
  ASSERT_TRUE(s.push(force_x(100.0), 0.0));  // before the start: not averaged in
  ASSERT_TRUE(s.push(force_x(4.0), 0.001));
  s.restart();
  s.collect();
  EXPECT_EQ(s.reading(0.002).force[0], 4.0) << "the first update takes the newest";
  for (double f : {1.0, 2.0, 6.0}) ASSERT_TRUE(s.push(force_x(f), 0.003));
  s.collect();
  EXPECT_DOUBLE_EQ(s.reading(0.004).force[0], 3.0);
  s.collect();  // nothing new: the last reading holds
  EXPECT_DOUBLE_EQ(s.reading(0.005).force[0], 3.0);
  ASSERT_TRUE(s.push(force_x(7.0), 0.006));
  s.collect();
  EXPECT_EQ(s.reading(0.007).force[0], 7.0);
}

TEST(SensorInput, WithoutAveragingAnUpdateTakesTheNewest) {
  SensorInput s;
  s.configure(0.1, false);
  s.restart();
  for (double f : {1.0, 2.0, 6.0}) ASSERT_TRUE(s.push(force_x(f), 0.0));
  s.collect();
  EXPECT_EQ(s.reading(0.001).force[0], 6.0);
}

TEST(SensorInput, AReadingOlderThanTheTimeoutIsNone) {
  SensorInput s;
  s.configure(0.05, true);
  s.restart();
  ASSERT_TRUE(s.push(force_x(5.0), 1.0));
  s.collect();
  EXPECT_EQ(s.reading(1.04).force[0], 5.0);
  EXPECT_FALSE(s.stale());
  s.collect();
  EXPECT_EQ(s.reading(1.06).force[0], 0.0);
  EXPECT_TRUE(s.stale());
  ASSERT_TRUE(s.push(force_x(6.0), 1.07));
  s.collect();
  EXPECT_EQ(s.reading(1.08).force[0], 6.0);
  EXPECT_FALSE(s.stale()) << "back once a reading arrives";
}

TEST(SensorInput, ANonFiniteReadingIsRefusedAndTheLastGoodOneStays) {
  SensorInput s;
  s.configure(0.05, false);
  EXPECT_FALSE(s.push(force_x(std::numeric_limits<double>::quiet_NaN()), 0.0));
  const double good[3] = {1.0, 2.0, 3.0}, torque[3] = {0.1, 0.2, 0.3};
  ASSERT_TRUE(s.read_hardware(0.0, good, torque));
  const double bad[3] = {1.0, std::numeric_limits<double>::infinity(), 3.0};
  EXPECT_FALSE(s.read_hardware(0.01, bad, torque));
  EXPECT_EQ(s.rejected(), 1u);
  s.collect();
  const fdcc_wrench w = s.reading(0.02);
  EXPECT_EQ(w.force[1], 2.0);
  EXPECT_EQ(w.torque[2], 0.3);
  // The good reading keeps its age: it goes stale as a silent sensor does.
  s.collect();
  EXPECT_EQ(s.reading(0.06).force[1], 0.0);
  EXPECT_TRUE(s.stale());
  ASSERT_TRUE(s.read_hardware(0.07, nullptr, torque));  // a null half reads zero
  s.collect();
  EXPECT_EQ(s.reading(0.07).force[0], 0.0);
  EXPECT_EQ(s.reading(0.07).torque[0], 0.1);
}

TEST(Mailbox, TheReaderSeesTheNewestValueOnceAndNeverATornOne) {
  struct Pair {
    double a, b;  // always equal when written
  };
  Mailbox<Pair> box;
  Pair out{};
  EXPECT_FALSE(box.read(out));
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (int i = 1; i <= 200000; ++i) box.write(Pair{double(i), double(i)});
    done = true;
  });
  double last = 0.0;
  bool finished = false;
  while (!finished) {
    // A read after the writer is seen done sees its last value (unless
    // an earlier read took it).
    finished = done.load();
    if (box.read(out)) {
      ASSERT_EQ(out.a, out.b);
      ASSERT_GT(out.a, last) << "each read a newer value, never an older or the same";
      last = out.a;
    }
  }
  writer.join();
  EXPECT_EQ(last, 200000.0);
  EXPECT_FALSE(box.read(out));
}

// The real-time core on a UR10 whose driver lists the joints in reverse.
class Core : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = std::make_unique<fdcc::Model>(fdcc_bridge_test::ur10());
    ctrl_ = std::make_unique<fdcc::Controller>(*model_, "tcp", "sensor_link");
    chain_ = model_->joint_names();
    driver_names_.assign(chain_.rbegin(), chain_.rend());
    core_.bind(ctrl_.get(), JointOrder(driver_names_, chain_), true);
    core_.sensor().configure(0.1, true);
    const double chain_q[6] = {0.0, -1.2, 1.5, -1.9, -1.57, 0.0};
    for (int k = 0; k < 6; ++k) q_[k] = chain_q[5 - k];  // driver order
  }

  std::unique_ptr<fdcc::Model> model_;
  std::unique_ptr<fdcc::Controller> ctrl_;
  std::vector<std::string> chain_, driver_names_;
  RealtimeCore core_;
  double q_[6];
};

TEST_F(Core, HoldsStillAfterAStartAndAnswersInTheDriversOrder) {
  EXPECT_FALSE(core_.has_command());
  const fdcc_wrench push = force_x(50.0);
  core_.post_target_wrench(push);  // posted before the start: dropped
  ASSERT_EQ(core_.start(q_), FDCC_OK);
  EXPECT_TRUE(core_.has_command());
  double cmd[6], qd[6];
  for (int i = 0; i < 10; ++i) ASSERT_EQ(core_.update(0.008 * i, q_, 0.008, cmd, qd), FDCC_OK);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(cmd[k], q_[k], 1e-9) << driver_names_[k];
  fdcc_state state{};
  EXPECT_TRUE(core_.take_state(state));
  EXPECT_FALSE(core_.take_state(state)) << "each state once";
}

TEST_F(Core, ASensedPushMovesTheCommandAndATareZeroesIt) {
  ASSERT_EQ(core_.start(q_), FDCC_OK);
  double cmd[6];
  ASSERT_TRUE(core_.sensor().push(force_x(10.0), 0.0));
  ASSERT_EQ(core_.update(0.001, q_, 0.008, cmd, nullptr), FDCC_OK);
  double moved = 0.0;
  for (int k = 0; k < 6; ++k) moved += std::abs(cmd[k] - q_[k]);
  EXPECT_GT(moved, 1e-7) << "a 10 N push moves the command";
  // The tare handshake: a request waits for an update to take the reading.
  std::atomic<bool> stop{false};
  std::thread rt([&] {
    double c[6];
    std::copy(q_, q_ + 6, c);  // the arm follows its command
    for (int i = 0; !stop; ++i) {
      core_.sensor().push(force_x(10.0), 0.002 + 0.001 * i);
      core_.update(0.002 + 0.001 * i, c, 0.008, c, nullptr);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  // Untared, the state's sensor wrench (base axes) is the 10 N push.
  fdcc_state state{};
  while (!core_.take_state(state)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const auto magnitude = [](const fdcc_state& s) {
    return std::sqrt(s.sensor_wrench[0] * s.sensor_wrench[0] + s.sensor_wrench[1] * s.sensor_wrench[1] +
                     s.sensor_wrench[2] * s.sensor_wrench[2]);
  };
  EXPECT_NEAR(magnitude(state), 10.0, 0.1);
  EXPECT_EQ(core_.tare(2.0), RealtimeCore::Tare::kDone);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a few updates after it
  stop = true;
  rt.join();
  ASSERT_TRUE(core_.take_state(state));
  // (What is left is the filter settling as the arm moves.)
  EXPECT_LT(magnitude(state), 1e-2) << "the tared reading is the zero";
}

TEST_F(Core, AJointThatCannotBeTrueHoldsTheCommandAndIsReportedOnce) {
  ASSERT_EQ(core_.start(q_), FDCC_OK);
  double good[6], cmd[6];
  ASSERT_EQ(core_.update(0.0, q_, 0.008, good, nullptr), FDCC_OK);
  double bad[6];
  std::copy(q_, q_ + 6, bad);
  bad[5] = 20.0;  // the driver's last joint: the chain's first, beyond +-2 pi
  EXPECT_EQ(core_.update(0.008, bad, 0.008, cmd, nullptr), FDCC_ERR_MEASUREMENT);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(cmd[k], good[k]) << "the last good command holds";
  const Health h = core_.health();
  EXPECT_TRUE(h.measurement_bad);
  EXPECT_EQ(h.failed_updates, 0u) << "counted as a measurement rejection only";
  EXPECT_EQ(h.measurement_rejections, 1u);
  std::vector<double> fault_q;
  double tolerance = -1.0;
  ASSERT_TRUE(core_.fault(fault_q, tolerance));
  EXPECT_EQ(fault_q[0], 20.0) << "in chain order";
  EXPECT_GE(tolerance, 0.0);
  EXPECT_EQ(core_.update(0.016, q_, 0.008, cmd, nullptr), FDCC_OK);
  EXPECT_FALSE(core_.health().measurement_bad);
  core_.end_fault();
  EXPECT_FALSE(core_.fault(fault_q, tolerance));
}

TEST_F(Core, LiveParametersAreCheckedAsAWholeAndReachTheEngine) {
  fdcc_bridge::LiveParams live;
  fdcc_params running{};
  ASSERT_EQ(fdcc_controller_get_params(ctrl_->get(), &running), FDCC_OK);
  live.start(running);
  std::vector<fdcc_bridge::LiveParams::Entry> damping = live.bind_group("damping", *ctrl_);
  ASSERT_EQ(damping.size(), 6u);
  EXPECT_EQ(damping[0].name, "trans_x");
  EXPECT_NE(damping[0].description.find("(N s/m)"), std::string::npos) << damping[0].description;
  // A row without an fdcc_params field (after ABI 3) goes by its path.
  std::vector<fdcc_bridge::LiveParams::Entry> stabilizer = live.bind_group("stabilizer", *ctrl_);
  auto margin = std::find_if(stabilizer.begin(), stabilizer.end(), [](const auto& e) { return e.name == "margin"; });
  ASSERT_NE(margin, stabilizer.end());
  EXPECT_EQ(live.skipped(), 0u);
  ASSERT_EQ(core_.start(q_), FDCC_OK);
  std::string why;
  *damping[2].value = -1.0;
  EXPECT_FALSE(live.apply(core_, why));
  EXPECT_NE(why.find("damping"), std::string::npos) << why;
  *damping[2].value = 450.0;
  *margin->value = 0.5;  // below the row's minimum of 1
  EXPECT_FALSE(live.apply(core_, why));
  EXPECT_NE(why.find("stabilizer/margin"), std::string::npos) << why;
  *margin->value = 3.0;
  ASSERT_TRUE(live.apply(core_, why)) << why;
  double cmd[6];
  ASSERT_EQ(core_.update(0.0, q_, 0.008, cmd, nullptr), FDCC_OK);
  EXPECT_EQ(ctrl_->param("damping/trans_z"), 450.0);
  EXPECT_EQ(ctrl_->param("stabilizer/margin"), 3.0);
  EXPECT_EQ(core_.take_rejected_params(), 0u);
}

TEST_F(Core, EveryLiveRowHasAGroupFlagsAndCountsAmongThem) {
  const std::vector<std::string> groups = fdcc_bridge::LiveParams::live_groups();
  for (const char* g : {"", "stiffness", "solver", "pd_gains/trans_x", "stabilizer", "gravity", "workspace"}) {
    EXPECT_NE(std::find(groups.begin(), groups.end(), g), groups.end()) << "'" << g << "'";
  }
  fdcc_bridge::LiveParams live;
  fdcc_params running{};
  ASSERT_EQ(fdcc_controller_get_params(ctrl_->get(), &running), FDCC_OK);
  live.start(running);
  std::size_t bound = 0, rows = 0;
  for (const std::string& g : groups) bound += live.bind_group(g, *ctrl_).size();
  for (const fdcc::ParamRow& row : fdcc::param_table()) rows += row.live ? 1 : 0;
  EXPECT_EQ(bound, rows) << "every live row is bound once";
  EXPECT_EQ(live.skipped(), 0u);
  fdcc_bridge::LiveParams again;
  again.start(running);
  const auto kind_of = [&](const std::string& group, const std::string& name) {
    for (const auto& e : again.bind_group(group, *ctrl_)) {
      if (e.name == name) return e.kind;
    }
    return -1;
  };
  EXPECT_EQ(kind_of("stabilizer", "enabled"), FDCC_PARAM_FLAG);
  EXPECT_EQ(kind_of("solver", "iterations"), FDCC_PARAM_COUNT);
  EXPECT_EQ(kind_of("", "twist_timeout"), FDCC_PARAM_NUMBER);
  // The force controller's spring is the engine's: its six stiffness rows.
  const std::set<std::string> fixed = fdcc_bridge::LiveParams::set_by_force_control();
  EXPECT_EQ(fixed, (std::set<std::string>{"stiffness/trans_x", "stiffness/trans_y", "stiffness/trans_z",
                                          "stiffness/rot_x", "stiffness/rot_y", "stiffness/rot_z"}));
  EXPECT_TRUE(again.bind_group("stiffness", *ctrl_, fixed).empty());
}

// The notices of one check, joined.
std::string said(fdcc_bridge::HealthReport& report, RealtimeCore& core, const fdcc::Model& model, double now_s) {
  std::vector<fdcc_bridge::Notice> notices;
  report.check(core, model, now_s, notices);
  std::string all;
  for (const auto& n : notices) all += std::string(n.warning ? "W: " : "I: ") + n.text + "\n";
  return all;
}

TEST_F(Core, TheReportSaysOnceWhenTheSensorDiesRemindsAndSaysWhenItIsBack) {
  fdcc_bridge::HealthReport report;
  report.configure("ft_sensor_wrench", "", 0.1);
  ASSERT_EQ(core_.start(q_), FDCC_OK);
  double cmd[6];
  ASSERT_TRUE(core_.sensor().push(force_x(1.0), 0.0));
  ASSERT_EQ(core_.update(0.01, q_, 0.008, cmd, nullptr), FDCC_OK);
  EXPECT_EQ(said(report, core_, *model_, 100.0), "");
  ASSERT_EQ(core_.update(0.5, q_, 0.008, cmd, nullptr), FDCC_OK);  // no reading for 0.49 s
  EXPECT_EQ(said(report, core_, *model_, 101.0),
            "W: no ft_sensor_wrench for more than 0.1 s: sensor lost, holding the tool where it is\n");
  EXPECT_TRUE(ctrl_->holding()) << "the engine was told";
  EXPECT_EQ(said(report, core_, *model_, 102.0), "") << "a reminder only every 10 s";
  EXPECT_EQ(said(report, core_, *model_, 111.5), "W: still no good ft_sensor_wrench; holding\n");
  ASSERT_TRUE(core_.sensor().push(force_x(1.0), 0.6));
  ASSERT_EQ(core_.update(0.61, q_, 0.008, cmd, nullptr), FDCC_OK);
  EXPECT_EQ(said(report, core_, *model_, 112.0), "I: ft_sensor_wrench is back; the hold ends at the next target\n");
  EXPECT_EQ(said(report, core_, *model_, 113.0), "");
  EXPECT_TRUE(ctrl_->holding()) << "until a target arrives";
  core_.post_target_wrench(fdcc_wrench{});
  ASSERT_EQ(core_.update(0.62, q_, 0.008, cmd, nullptr), FDCC_OK);
  EXPECT_FALSE(ctrl_->holding());
  EXPECT_EQ(said(report, core_, *model_, 114.0), "I: a new target: the hold is over\n");
}

TEST_F(Core, ASensorThatNeverSpokeIsNotThereYetNotLost) {
  fdcc_bridge::HealthReport report;
  report.configure("ft_sensor_wrench", "", 0.1);
  ASSERT_EQ(core_.start(q_), FDCC_OK);
  double cmd[6];
  ASSERT_EQ(core_.update(0.5, q_, 0.008, cmd, nullptr), FDCC_OK);
  EXPECT_TRUE(core_.health().sensor_stale);
  EXPECT_FALSE(core_.health().sensor_lost);
  EXPECT_FALSE(ctrl_->holding()) << "no reading ever: a zero wrench, as before it is connected";
  EXPECT_EQ(said(report, core_, *model_, 100.0), "W: no ft_sensor_wrench for more than 0.1 s; using a zero wrench\n");
  ASSERT_TRUE(core_.sensor().push(force_x(1.0), 0.6));
  ASSERT_EQ(core_.update(0.61, q_, 0.008, cmd, nullptr), FDCC_OK);
  EXPECT_EQ(said(report, core_, *model_, 101.0), "I: ft_sensor_wrench is back\n");
  EXPECT_FALSE(ctrl_->holding());
}

TEST_F(Core, TheDiagnosisIsAnErrorWhileHoldingAndOkOnceTheHoldIsOver) {
  fdcc_bridge::Diagnoser diagnoser;
  using Level = fdcc_bridge::Diagnosis::Level;
  EXPECT_EQ(diagnoser.diagnose(core_.health(), 0.0).summary, "stopped");
  ASSERT_EQ(core_.start(q_), FDCC_OK);
  double cmd[6];
  ASSERT_TRUE(core_.sensor().push(force_x(1.0), 0.0));
  for (int i = 1; i <= 10; ++i) ASSERT_EQ(core_.update(0.008 * i, q_, 0.008, cmd, nullptr), FDCC_OK);
  fdcc_bridge::Diagnosis d = diagnoser.diagnose(core_, 1.0);
  EXPECT_EQ(d.level, Level::kOk) << d.summary;
  EXPECT_EQ(d.summary, "running");
  const auto p99 = std::find_if(d.values.begin(), d.values.end(), [](const auto& kv) {
    return kv.first == "update time p99 (us)";
  });
  ASSERT_NE(p99, d.values.end());
  EXPECT_GT(std::stod(p99->second), 0.0) << "ten updates timed";
  EXPECT_LT(std::stod(p99->second), 1000.0) << "a plain update takes well under a millisecond";
  ASSERT_EQ(core_.update(0.5, q_, 0.008, cmd, nullptr), FDCC_OK);  // the sensor silent for 0.4 s
  d = diagnoser.diagnose(core_.health(), 2.0);
  EXPECT_EQ(d.level, Level::kError);
  EXPECT_EQ(d.summary, "holding: the sensor was lost");
  auto value = [&](const std::string& key) {
    for (const auto& [k, v] : d.values) {
      if (k == key) return v;
    }
    return std::string("(none)");
  };
  EXPECT_EQ(value("holding (lost sensor)"), "yes");
  EXPECT_EQ(value("sensor"), "lost (silent)");
  EXPECT_EQ(value("control rate (Hz)"), "1") << "one update in the second";
  ASSERT_TRUE(core_.sensor().push(force_x(1.0), 0.6));
  core_.post_target_wrench(fdcc_wrench{});
  ASSERT_EQ(core_.update(0.61, q_, 0.008, cmd, nullptr), FDCC_OK);
  d = diagnoser.diagnose(core_.health(), 3.0);
  EXPECT_EQ(d.level, Level::kOk) << d.summary;
  // A failing cycle is an error once; then OK again.
  EXPECT_NE(core_.update(0.62, q_, 0.0, cmd, nullptr), FDCC_OK);
  d = diagnoser.diagnose(core_.health(), 4.0);
  EXPECT_EQ(d.level, Level::kError);
  EXPECT_EQ(d.summary.rfind("1 control cycles failed", 0), 0u) << d.summary;
  EXPECT_EQ(diagnoser.diagnose(core_.health(), 4.5).level, Level::kError) << "for a second, not one tick";
  EXPECT_EQ(diagnoser.diagnose(core_.health(), 5.0).level, Level::kOk);
}

TEST_F(Core, AnUpdateLongerThanItsPeriodIsAnOverrunAndAWarning) {
  fdcc_bridge::Diagnoser diagnoser;
  using Level = fdcc_bridge::Diagnosis::Level;
  ASSERT_EQ(core_.start(q_), FDCC_OK);
  double cmd[6];
  ASSERT_TRUE(core_.sensor().push(force_x(1.0), 0.0));
  for (int i = 1; i <= 5; ++i) ASSERT_EQ(core_.update(0.008 * i, q_, 0.008, cmd, nullptr), FDCC_OK);
  EXPECT_EQ(core_.health().overruns, 0u) << "an update takes microseconds of its 8 ms";
  EXPECT_EQ(diagnoser.diagnose(core_, 1.0).level, Level::kOk);
  // A 10 ns period: no update is that fast (the engine accepts the period).
  ASSERT_EQ(core_.update(0.04 + 1e-8, q_, 1e-8, cmd, nullptr), FDCC_OK);
  EXPECT_EQ(core_.health().overruns, 1u);
  const fdcc_bridge::Diagnosis d = diagnoser.diagnose(core_, 2.0);
  EXPECT_EQ(d.level, Level::kWarn) << d.summary;
  EXPECT_NE(d.summary.find("1 updates took longer than their period"), std::string::npos) << d.summary;
}

TEST_F(Core, AJointCommandedNearItsLimitIsAWarning) {
  fdcc_bridge::Diagnoser diagnoser;
  ASSERT_EQ(core_.start(q_), FDCC_OK);
  double cmd[6];
  core_.watch_limits(*model_, 0.05);
  ASSERT_EQ(core_.update(0.008, q_, 0.008, cmd, nullptr), FDCC_OK);
  EXPECT_EQ(core_.health().near_limit, -1) << "the start posture is clear of its limits";
  // A margin wider than any joint's range: every joint is near a limit.
  core_.watch_limits(*model_, 100.0);
  ASSERT_EQ(core_.update(0.016, q_, 0.008, cmd, nullptr), FDCC_OK);
  EXPECT_EQ(core_.health().near_limit, 0);
  const fdcc_bridge::Diagnosis d = diagnoser.diagnose(core_, 1.0);
  EXPECT_EQ(d.level, fdcc_bridge::Diagnosis::Level::kWarn);
  EXPECT_EQ(d.summary, "joint 0 (chain order) commanded near its position limit");
}

TEST(SensorInput, AReadingRepeatedBitForBitPastTheFreezeTimeoutIsLost) {
  SensorInput s;
  s.configure(0.1, true, 0.5);
  double t = 0.0;
  for (; t < 1.0; t += 0.01) {
    ASSERT_TRUE(s.push(force_x(1.0 + 1e-6 * std::sin(100 * t)), t));  // live: noise
    s.collect();
    s.reading(t);
    ASSERT_FALSE(s.lost()) << t;
  }
  for (; t < 1.45; t += 0.01) {  // the driver died and repeats its last value
    ASSERT_TRUE(s.push(force_x(2.0), t));
    s.collect();
    s.reading(t);
    EXPECT_FALSE(s.frozen()) << "not yet: " << t;
  }
  for (; t < 1.6; t += 0.01) {
    ASSERT_TRUE(s.push(force_x(2.0), t));
    s.collect();
    s.reading(t);
  }
  EXPECT_TRUE(s.frozen());
  EXPECT_TRUE(s.lost());
  EXPECT_FALSE(s.stale());
  ASSERT_TRUE(s.push(force_x(2.5), t));
  s.collect();
  s.reading(t);
  EXPECT_FALSE(s.lost()) << "a new value: alive again";
  SensorInput off;
  off.configure(0.1, true);  // no freeze timeout: never frozen
  for (t = 0.0; t < 5.0; t += 0.01) {
    ASSERT_TRUE(off.push(force_x(2.0), t));
    off.collect();
    off.reading(t);
  }
  EXPECT_FALSE(off.lost());
}

TEST(SensorInput, ADisputedSensorThatNeverSpokeIsLostNotAbsent) {
  SensorInput s;
  s.configure(0.1, true);
  s.collect();
  s.reading(1.0);
  EXPECT_TRUE(s.stale());
  EXPECT_FALSE(s.lost()) << "not there yet";
  s.disputed();  // two publishers from the start: a sensor is there
  EXPECT_TRUE(s.lost());
}

TEST(SensorInput, AFrozenHardwareReadingIsLostToo) {
  SensorInput s;
  s.configure(0.1, false, 0.2);
  const double f[3] = {1.0, 2.0, 3.0}, m[3] = {0.0, 0.0, 0.0};
  for (double t = 0.0; t < 0.3; t += 0.002) {
    ASSERT_TRUE(s.read_hardware(t, f, m));
    s.collect();
    s.reading(t);
  }
  EXPECT_TRUE(s.frozen());
}

TEST_F(Core, TheReportCountsFailedCyclesAndNamesAJointThatCannotBeTrue) {
  fdcc_bridge::HealthReport report;
  report.configure("ft_sensor_wrench", "", 0.1);
  ASSERT_EQ(core_.start(q_), FDCC_OK);
  double cmd[6];
  EXPECT_EQ(core_.update(0.0, q_, -1.0, cmd, nullptr), FDCC_ERR_INVALID_PERIOD);
  EXPECT_EQ(core_.update(0.0, q_, -1.0, cmd, nullptr), FDCC_ERR_INVALID_PERIOD);
  EXPECT_NE(said(report, core_, *model_, 0.0).find("W: 2 control cycles failed (last status 9: invalid period)"),
            std::string::npos);
  double bad[6];
  std::copy(q_, q_ + 6, bad);
  bad[5] = 20.0;  // the chain's first joint
  EXPECT_EQ(core_.update(0.0, bad, 0.008, cmd, nullptr), FDCC_ERR_MEASUREMENT);
  const std::string fault = said(report, core_, *model_, 10.0);
  EXPECT_NE(fault.find(chain_[0]), std::string::npos) << fault;
  EXPECT_EQ(fault.find("control cycles failed"), std::string::npos) << "reported by joint only";
  ASSERT_EQ(core_.update(0.0, q_, 0.008, cmd, nullptr), FDCC_OK);
  EXPECT_EQ(said(report, core_, *model_, 11.0), "I: measured joints are within their limits again; control resumes\n");
}

TEST_F(Core, ATargetTwistBeyondTheEnginesLimitsIsRefusedAndSaysWhy) {
  std::string why;
  const double nan_twist[6] = {0.0, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(core_.post_target_twist(nan_twist, false, why), RealtimeCore::Twist::kNonFinite);
  EXPECT_EQ(why, "with NaN/Inf rejected");
  const double fast[6] = {FDCC_MAX_TARGET_SPEED * 1.01, 0.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(core_.post_target_twist(fast, false, why), RealtimeCore::Twist::kTooFast);
  EXPECT_NE(why.find("at most"), std::string::npos) << why;
  const double turning[6] = {0.0, 0.0, 0.0, 0.0, 0.0, FDCC_MAX_TARGET_TURN_RATE * 1.01};
  EXPECT_EQ(core_.post_target_twist(turning, true, why), RealtimeCore::Twist::kTooFast);
  // At the limits it goes to the engine, which takes it.
  ASSERT_EQ(core_.start(q_), FDCC_OK);
  const double jog[6] = {0.0, 0.0, 0.01, 0.0, 0.0, 0.0};
  ASSERT_EQ(core_.post_target_twist(jog, false, why), RealtimeCore::Twist::kPosted);
  double cmd[6];
  for (int i = 0; i < 10; ++i) ASSERT_EQ(core_.update(0.008 * i, q_, 0.008, cmd, nullptr), FDCC_OK);
  double moved = 0.0;
  for (int k = 0; k < 6; ++k) moved += std::abs(cmd[k] - q_[k]);
  EXPECT_GT(moved, 1e-4) << "the jog moves the arm";
  const double at_limit[6] = {FDCC_MAX_TARGET_SPEED, 0.0, 0.0, 0.0, 0.0, FDCC_MAX_TARGET_TURN_RATE};
  EXPECT_EQ(core_.post_target_twist(at_limit, false, why), RealtimeCore::Twist::kPosted);
}

TEST_F(Core, ATareBeforeTheStartIsRefused) {
  EXPECT_EQ(core_.tare(0.01), RealtimeCore::Tare::kNotRunning);
}

// Frames, against closed forms.
fdcc_pose about_z(double angle, double x, double y, double z) {
  return fdcc_pose{{x, y, z}, {0.0, 0.0, std::sin(angle / 2), std::cos(angle / 2)}};
}

TEST(Frames, APoseAndItsTransformAreOne) {
  // A pose through the rotation matrix and back: the same rotation (q or -q).
  const fdcc_pose in{{0.1, -0.2, 0.3}, {0.3, -0.5, 0.1, -0.8}};
  const fdcc_pose out = Rigid::of(in).pose();
  const double n = std::sqrt(0.09 + 0.25 + 0.01 + 0.64);
  double dot = 0.0;
  for (int i = 0; i < 4; ++i) dot += out.orientation[i] * in.orientation[i] / n;
  EXPECT_NEAR(std::abs(dot), 1.0, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(out.position[i], in.position[i]);
  // Half turns about x, y and a tilted axis (the conversion's other
  // branches): the same rotation back.
  const double h = std::sqrt(0.5);
  for (const fdcc_pose& p : {fdcc_pose{{0, 0, 0}, {1, 0, 0, 0}}, fdcc_pose{{0, 0, 0}, {0, 1, 0, 0}},
                             fdcc_pose{{0, 0, 0}, {h, 0.0, h, 1e-3}}, fdcc_pose{{0, 0, 0}, {0.0, h, h, -1e-3}}}) {
    const Rigid a = Rigid::of(p), b = Rigid::of(a.pose());
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(a.r[i], b.r[i], 1e-12) << i;
  }
  const Rigid t = Rigid::of(in);
  const Rigid round = t * t.inverse();
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(round.r[i], i % 4 == 0 ? 1.0 : 0.0, 1e-12);
  for (double v : round.t) EXPECT_NEAR(v, 0.0, 1e-12);
}

TEST(Frames, TheTargetOfTheEndEffectorBecomesTheComplianceFramesTarget) {
  // The compliance frame 0.1 m along the end effector's z, turned 90 deg
  // about it; the end effector's target 1 m along x of a frame that is
  // itself turned 90 deg about the base's z.
  const Frames frames(Rigid::of(about_z(M_PI / 2, 0.0, 0.0, 0.1)), Rigid{});
  const fdcc_pose target = frames.compliance_target(Rigid::of(about_z(M_PI / 2, 0.0, 0.0, 0.0)),
                                                    fdcc_pose{{1.0, 0.0, 0.0}, {0.0, 0.0, 0.0, 1.0}});
  EXPECT_NEAR(target.position[0], 0.0, 1e-12);
  EXPECT_NEAR(target.position[1], 1.0, 1e-12);
  EXPECT_NEAR(target.position[2], 0.1, 1e-12);
  // 180 deg about z in all: (0, 0, 1, 0) up to sign.
  EXPECT_NEAR(std::abs(target.orientation[2]), 1.0, 1e-12);
}

TEST(Frames, TheEndEffectorsTwistIsTheComplianceFramesMovedToItsPoint) {
  // The end effector 0.2 m below the compliance frame (along its z); the
  // compliance frame turning at 1 rad/s about the base's x: the end
  // effector's point moves at w x r = (1, 0, 0) x (0, 0, -0.2) = (0, 0.2, 0).
  const Frames frames(Rigid::of(fdcc_pose{{0.0, 0.0, 0.2}, {0.0, 0.0, 0.0, 1.0}}), Rigid{});
  const double twist[6] = {0.01, 0.0, 0.0, 1.0, 0.0, 0.0};
  const fdcc_bridge::EndEffector ee = frames.end_effector(fdcc_pose{{0.5, 0.0, 1.0}, {0.0, 0.0, 0.0, 1.0}}, twist);
  EXPECT_NEAR(ee.pose.position[2], 0.8, 1e-12);
  EXPECT_NEAR(ee.twist[0], 0.01, 1e-12);
  EXPECT_NEAR(ee.twist[1], 0.2, 1e-12);
  EXPECT_NEAR(ee.twist[2], 0.0, 1e-12);
  EXPECT_EQ(ee.twist[3], 1.0);
}

TEST(Frames, AWrenchAtTheCompliancePointIsMovedToTheLinksOriginAndAxes) {
  // tcp_offset: the compliance point 0.2 m along the link's z. A 10 N
  // force along the base's x at the compliance point, the link turned 90
  // deg about z: at the link's origin the moment (p_c - p_link) x f =
  // (0, 0, 0.2) x (10, 0, 0) = (0, 2, 0) in base axes; in the link's axes
  // force (0, -10, 0) and moment (2, 0, 0).
  const Frames frames(Rigid{}, Rigid::of(fdcc_pose{{0.0, 0.0, 0.2}, {0.0, 0.0, 0.0, 1.0}}));
  const double wrench[6] = {10.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const std::array<double, 6> w = frames.in_link(about_z(M_PI / 2, 1.0, 2.0, 3.0), wrench);
  const std::array<double, 6> expected{0.0, -10.0, 0.0, 2.0, 0.0, 0.0};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(w[i], expected[i], 1e-12) << i;
}

// The table read through a framework's getter (here a map).
fdcc_bridge::ParamGetter from(const std::map<std::string, fdcc_bridge::ParamValue>& values) {
  return [values](const std::string& path) {
    const auto found = values.find(path);
    return found == values.end() ? fdcc_bridge::ParamValue{} : found->second;
  };
}

fdcc_bridge::ParamValue number(double x) {
  fdcc_bridge::ParamValue v;
  v.kind = fdcc_bridge::ParamValue::Kind::kNumber;
  v.number = x;
  return v;
}
fdcc_bridge::ParamValue flag(bool b) {
  fdcc_bridge::ParamValue v;
  v.kind = fdcc_bridge::ParamValue::Kind::kFlag;
  v.flag = b;
  return v;
}
fdcc_bridge::ParamValue text(const std::string& t) {
  fdcc_bridge::ParamValue v;
  v.kind = fdcc_bridge::ParamValue::Kind::kText;
  v.text = t;
  return v;
}
fdcc_bridge::ParamValue list(std::vector<fdcc_bridge::ParamValue> items) {
  fdcc_bridge::ParamValue v;
  v.kind = fdcc_bridge::ParamValue::Kind::kList;
  v.items = std::move(items);
  return v;
}

std::string refusal(const std::map<std::string, fdcc_bridge::ParamValue>& values) {
  fdcc_bridge::EngineParams e;
  try {
    fdcc_bridge::read_table(from(values), e);
  } catch (const fdcc_bridge::ParamError& error) {
    return error.path() + ": " + error.what();
  }
  return "accepted";
}

TEST(ParamSource, EveryRowIsReadByItsPathOrAnAliasWithItsKindAndRange) {
  fdcc_bridge::EngineParams e;
  fdcc_bridge::read_table(from({{"stiffness/trans_z", number(800.0)},
                                {"hand_frame_control", flag(true)},
                                {"stabilizer/margin", number(4.0)},
                                {"limits/linear_velocity", number(std::numeric_limits<double>::infinity())}}),
                          e);
  EXPECT_EQ(e.params.stiffness[2], 800.0);
  EXPECT_TRUE(std::isinf(e.params.max_cartesian_velocity[0])) << "infinity: off";
  EXPECT_EQ(e.params.hand_frame_control, 1);
  // A row added after ABI 3 has no field: it is set on the controller by path.
  ASSERT_EQ(e.by_path.size(), 1u);
  EXPECT_EQ(e.by_path[0], (std::pair<std::string, double>{"stabilizer/margin", 4.0}));
  // An alias counts as its row; the path wins over it.
  for (const fdcc::ParamRow& row : fdcc::param_table()) {
    if (row.aliases.empty() || row.kind != FDCC_PARAM_NUMBER) continue;
    fdcc_bridge::EngineParams a, both;
    const double low = row.min_value, high = std::isfinite(row.max_value) ? row.max_value : row.min_value + 1.0;
    fdcc_bridge::read_table(from({{row.aliases[0], number(high)}}), a);
    fdcc_bridge::read_table(from({{row.aliases[0], number(high)}, {row.path, number(low)}}), both);
    double va = 0.0, vb = 0.0;
    ASSERT_EQ(fdcc_params_get(&a.params, row.path.c_str(), &va), FDCC_OK) << row.path;
    ASSERT_EQ(fdcc_params_get(&both.params, row.path.c_str(), &vb), FDCC_OK);
    EXPECT_EQ(va, high) << row.aliases[0];
    EXPECT_EQ(vb, low) << row.path;
    break;
  }
}

TEST(ParamSource, AWrongTypeOrValueIsRefusedByThePathAsGiven) {
  EXPECT_EQ(refusal({{"hand_frame_control", number(1.0)}}), "hand_frame_control: must be true or false");
  EXPECT_EQ(refusal({{"stiffness/trans_x", flag(true)}}), "stiffness/trans_x: must be a number");
  const std::string negative = refusal({{"damping/trans_y", number(-5.0)}});
  EXPECT_EQ(negative.rfind("damping/trans_y: ", 0), 0u) << negative;
  EXPECT_EQ(refusal({{"some_other_node_key", number(1.0)}}), "accepted") << "not the table's: the caller's";
}

TEST(ParamSource, TheNamesOfAGroupMustBeKnownAndAGroupAMapping) {
  const auto groups = fdcc_bridge::groups_of(fdcc_bridge::known_paths(FDCC_SCOPE_CONTROLLER));
  const auto refused = [&](const std::vector<std::string>& names) {
    try {
      fdcc_bridge::check_names(names, groups);
    } catch (const fdcc_bridge::ParamError& e) {
      return e.path() + ": " + e.what();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused({"stiffness/trans_x", "joints", "tcp_offset/x", "unrelated"}), "accepted");
  EXPECT_EQ(refused({"stiffness"}), "stiffness: must be a mapping");
  const std::string typo = refused({"stiffness/trans_q"});
  EXPECT_EQ(typo.rfind("stiffness/trans_q: unknown (expected one of ", 0), 0u) << typo;
  EXPECT_NE(typo.find("trans_x"), std::string::npos);
  // The adapter keys are known by their scope: the nodelet's cycle is not
  // a controller's, a tcp_offset typo is one.
  const std::string tool = refused({"tcp_offset/qq"});
  EXPECT_EQ(tool.rfind("tcp_offset/qq: unknown (expected one of ", 0), 0u) << tool;
  const auto nodelet = fdcc_bridge::groups_of(fdcc_bridge::known_paths(FDCC_SCOPE_NODELET));
  EXPECT_TRUE(nodelet.at("").count("cycle"));
  EXPECT_FALSE(groups.at("").count("cycle"));
  EXPECT_FALSE(nodelet.at("").count("ft_sensor_handle")) << "the nodelet has no hardware handle";
}

/// The keys a controller needs, and nothing else.
std::map<std::string, fdcc_bridge::ParamValue> minimal_keys() {
  return {{"joints", list({text("a"), text("b")})},
          {"robot_base_link", text("base")},
          {"end_effector_link", text("tool0")}};
}

std::string key_refusal(std::map<std::string, fdcc_bridge::ParamValue> values, uint32_t adapter = FDCC_SCOPE_CONTROLLER) {
  try {
    fdcc_bridge::read_keys(from(values), adapter);
  } catch (const fdcc_bridge::ParamError& e) {
    return e.path() + ": " + e.what();
  }
  return "accepted";
}

TEST(AdapterKeys, TheSchemaHasTheKeysTheAdaptersReadWithDefaultsAndScopes) {
  std::map<std::string, fdcc::AdapterKey> keys;
  for (const fdcc::AdapterKey& k : fdcc::adapter_keys()) keys.emplace(k.path, k);
  ASSERT_TRUE(keys.count("publish_rate"));
  EXPECT_EQ(keys.at("publish_rate").kind, FDCC_PARAM_NUMBER);
  EXPECT_EQ(keys.at("publish_rate").unit, "Hz");
  EXPECT_TRUE(keys.at("publish_rate").min_excluded);
  EXPECT_EQ(keys.at("joints").kind, FDCC_PARAM_LIST);
  EXPECT_EQ(keys.at("joints").item_kind, FDCC_PARAM_TEXT);
  EXPECT_TRUE(keys.at("joints").required);
  EXPECT_EQ(keys.at("cycle").choices, (std::vector<std::string>{"timer", "joint_states"}));
  EXPECT_EQ(keys.at("cycle").default_text, "timer");
  EXPECT_TRUE(keys.at("ft_sensor_handle").applies(FDCC_SCOPE_CONTROLLER, FDCC_SCOPE_FORCE));
  EXPECT_FALSE(keys.at("ft_sensor_handle").applies(FDCC_SCOPE_CONTROLLER, FDCC_SCOPE_MOTION));
  EXPECT_FALSE(keys.count("ft_sensor_wrench_topic")) << "read by nothing: no row";
  fdcc_adapter_key out{};
  EXPECT_EQ(fdcc_adapter_key_at(fdcc_adapter_key_count(), &out), FDCC_ERR_INDEX);
  EXPECT_EQ(fdcc_adapter_key_choice_at(fdcc_adapter_key_count(), 0), nullptr);
}

TEST(AdapterKeys, GivenValuesAreCheckedAndTheRestAreTheirDefaults) {
  auto values = minimal_keys();
  values["publish_rate"] = number(250);
  values["nullspace/posture"] = list({number(0.5), number(-1.0)});
  const fdcc_bridge::KeyValues keys = fdcc_bridge::read_keys(from(values), FDCC_SCOPE_NODELET);
  EXPECT_EQ(keys.texts("joints"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(keys.number("publish_rate"), 250.0);
  EXPECT_EQ(keys.numbers("nullspace/posture"), (std::vector<double>{0.5, -1.0}));
  EXPECT_EQ(keys.number("ft_sensor_timeout"), 0.1);
  EXPECT_TRUE(keys.flag("ft_sensor_averaging"));
  EXPECT_EQ(keys.text("target_frame_topic"), "target_frame");
  EXPECT_EQ(keys.text("cycle"), "timer");
  EXPECT_EQ(keys.number("tcp_offset/qw"), 1.0);
  EXPECT_FALSE(keys.given("compliance_ref_link"));
  EXPECT_TRUE(std::isnan(keys.number("control_rate"))) << "derived from publish_rate by the nodelet";
  // A key the mode does not read is given back for a warning.
  values["ft_sensor_timeout"] = number(0.2);
  const auto unused = fdcc_bridge::read_keys(from(values), FDCC_SCOPE_CONTROLLER).unused_in(FDCC_SCOPE_MOTION);
  EXPECT_EQ(unused, (std::vector<std::string>{"ft_sensor_timeout"}));
}

TEST(AdapterKeys, AWrongKeyIsRefusedByItsPathWithWhatItMustBe) {
  auto with = [](const std::string& key, fdcc_bridge::ParamValue v) {
    auto values = minimal_keys();
    values[key] = std::move(v);
    return values;
  };
  EXPECT_EQ(key_refusal(minimal_keys()), "accepted");
  auto missing = minimal_keys();
  missing.erase("robot_base_link");
  EXPECT_EQ(key_refusal(missing).rfind("robot_base_link: is required", 0), 0u);
  EXPECT_EQ(key_refusal(with("publish_rate", number(0.0))), "publish_rate: must be in (0, 10000] Hz");
  EXPECT_EQ(key_refusal(with("publish_rate", text("fast"))), "publish_rate: must be a number");
  EXPECT_EQ(key_refusal(with("ft_sensor_timeout", number(std::numeric_limits<double>::infinity()))),
            "ft_sensor_timeout: must be finite");
  EXPECT_EQ(key_refusal(with("ft_sensor_averaging", number(1.0))), "ft_sensor_averaging: must be true or false");
  EXPECT_EQ(key_refusal(with("target_frame_topic", text(""))), "target_frame_topic: must not be empty");
  EXPECT_EQ(key_refusal(with("joints", list({text("a"), text("a")}))), "joints: lists 'a' twice");
  EXPECT_EQ(key_refusal(with("joints", text("a"))), "joints: must be a non-empty list");
  EXPECT_EQ(key_refusal(with("nullspace/posture", list({number(1.0), text("x")}))),
            "nullspace/posture: must contain only numbers");
  EXPECT_EQ(key_refusal(with("mode", text("gentle")), FDCC_SCOPE_NODELET),
            "mode: 'gentle' is not one of compliance, motion, force");
  EXPECT_EQ(key_refusal(with("ft_sensor_handle", text("wrench")), FDCC_SCOPE_NODELET),
            "ft_sensor_handle: is read only by the ros_control controllers, not by the nodelet");
  EXPECT_EQ(key_refusal(with("cycle", text("timer"))),
            "cycle: is read only by the nodelet, not by the ros_control controllers");
}

}  // namespace
