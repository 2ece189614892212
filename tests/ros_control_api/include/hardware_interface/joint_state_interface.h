// Stand-in for ros_control's hardware_interface/joint_state_interface.h (tests only).
#pragma once

#include <hardware_interface/internal/hardware_resource_manager.h>

#include <cassert>
#include <string>

namespace hardware_interface {

/// Read access to one joint's position, velocity and effort.
class JointStateHandle {
 public:
  JointStateHandle() = default;
  JointStateHandle(const std::string& name, const double* pos, const double* vel, const double* eff)
      : name_(name), pos_(pos), vel_(vel), eff_(eff) {
    require(pos, "Position");
    require(vel, "Velocity");
    require(eff, "Effort");
  }

  std::string getName() const { return name_; }
  double getPosition() const {
    assert(pos_);
    return *pos_;
  }
  double getVelocity() const {
    assert(vel_);
    return *vel_;
  }
  double getEffort() const {
    assert(eff_);
    return *eff_;
  }
  const double* getPositionPtr() const { return pos_; }
  const double* getVelocityPtr() const { return vel_; }
  const double* getEffortPtr() const { return eff_; }

 private:
  void require(const double* data, const char* what) const {
    if (data == nullptr) {
      throw HardwareInterfaceException("Cannot create handle '" + name_ + "'. " + what + " data pointer is null.");
    }
  }

  std::string name_;
  const double* pos_ = nullptr;
  const double* vel_ = nullptr;
  const double* eff_ = nullptr;
};

class JointStateInterface : public HardwareResourceManager<JointStateHandle> {};

}  // namespace hardware_interface
