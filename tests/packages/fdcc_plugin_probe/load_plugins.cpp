// Loads each fdcc_controllers controller type through pluginlib, as
// controller_manager does, from wherever the catkin workspace built it.
#include <controller_interface/controller_base.h>

#include <cstdio>
#include <pluginlib/class_loader.hpp>
#include <string>

int main() {
  const char* const types[] = {
      "fdcc_controllers/CartesianComplianceController",         "fdcc_controllers/CartesianMotionController",
      "fdcc_controllers/CartesianForceController",              "fdcc_controllers/VelocityCartesianComplianceController",
      "fdcc_controllers/VelocityCartesianMotionController",     "fdcc_controllers/VelocityCartesianForceController"};
  int loaded = 0;
  {
    pluginlib::ClassLoader<controller_interface::ControllerBase> loader("controller_interface",
                                                                        "controller_interface::ControllerBase");
    for (const char* type : types) {
      try {
        auto controller = loader.createUniqueInstance(type);
        std::printf("loaded %s from %s\n", type, loader.getClassLibraryPath(type).c_str());
        ++loaded;
      } catch (const std::exception& e) {
        std::printf("failed to load %s: %s\n", type, e.what());
      }
    }
  }
  std::printf("plugins: %d of 6 loaded\n", loaded);
  return loaded == 6 ? 0 : 1;
}
