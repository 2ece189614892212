// Stand-in for ros_control's hardware_interface/hardware_interface.h (tests only).
#pragma once

#include <exception>
#include <set>
#include <string>

namespace hardware_interface {

/// Base of every hardware interface; records the resources a controller claims.
class HardwareInterface {
 public:
  virtual ~HardwareInterface() = default;
  virtual void claim(std::string resource) { claims_.insert(std::move(resource)); }
  void clearClaims() { claims_.clear(); }
  std::set<std::string> getClaims() const { return claims_; }

 private:
  std::set<std::string> claims_;
};

/// Thrown on a missing resource or an invalid handle.
class HardwareInterfaceException : public std::exception {
 public:
  HardwareInterfaceException(const std::string& message) : msg(message) {}  // NOLINT: implicit as upstream
  const char* what() const noexcept override { return msg.c_str(); }

 private:
  std::string msg;
};

}  // namespace hardware_interface
