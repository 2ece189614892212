// The framework-neutral core under the ROS adapters (cpp/fdcc_bridge),
// without ROS: the joint order between a driver and the chain, and the
// sensor's way to the update (averaging, staleness, refused readings).
#include <fdcc_bridge/joint_order.h>
#include <fdcc_bridge/mailbox.h>
#include <fdcc_bridge/sensor_input.h>
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

namespace {

using fdcc_bridge::JointOrder;
using fdcc_bridge::JointOrderError;
using fdcc_bridge::Mailbox;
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

}  // namespace
