// controller_test_main.h: the main() of a test program that loads the
// controller plugins as controller_manager does: gtest and ROS started, a
// HangWatch below rostest's time limit, a spinner for the callbacks, and
// the pluginlib loader that `loader` points at while the tests run (every
// controller instance is gone before the loader is).
#pragma once

#include <controller_interface/controller_base.h>
#include <gtest/gtest.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>

#include "ros_test_support.h"

namespace fdcc_test {

using ControllerLoader = pluginlib::ClassLoader<controller_interface::ControllerBase>;

/// `hang_s`: when the stacks are printed (below the .test's time-limit);
/// `before`, `after`: run around the tests (a log capture, say).
template <class Before = void (*)(), class After = void (*)()>
int run_controller_tests(int argc, char** argv, const char* node, double hang_s, ControllerLoader*& loader,
                         Before before = [] {}, After after = [] {}) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, node);
  HangWatch watch(hang_s, {});
  ros::AsyncSpinner spinner(2);
  spinner.start();
  before();
  int result = 1;
  {
    ControllerLoader l("controller_interface", "controller_interface::ControllerBase");
    loader = &l;
    result = RUN_ALL_TESTS();
    loader = nullptr;
  }
  spinner.stop();
  after();
  return result;
}

}  // namespace fdcc_test
