// frames.h: the frame math an adapter needs between its messages and the
// engine, without a transform library: the engine's target and state are
// the compliance frame's, where messages speak of the end effector and of
// compliance_ref_link's origin and axes. All constant rigid transforms of
// the chain (the engine checks them rigid).
#pragma once

#include <fdcc/fdcc.h>

#include <array>

namespace fdcc_bridge {

/// A rigid transform: rotation (row-major 3x3) and translation; a point p
/// in its frame is r p + t in the parent's.
struct Rigid {
  std::array<double, 9> r{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 3> t{0, 0, 0};

  /// From a pose (its quaternion normalised).
  static Rigid of(const fdcc_pose& pose) noexcept;
  /// As a pose (a unit quaternion; its largest component positive).
  fdcc_pose pose() const noexcept;
  /// this * other: other's frame expressed in this one's parent.
  Rigid operator*(const Rigid& other) const noexcept;
  Rigid inverse() const noexcept;
  std::array<double, 3> rotate(const std::array<double, 3>& v) const noexcept;
  std::array<double, 3> rotate_back(const std::array<double, 3>& v) const noexcept;
};

/// The end effector's pose and twist (its point; base axes) from the
/// compliance frame's.
struct EndEffector {
  fdcc_pose pose;
  std::array<double, 6> twist;
};

/// The frames of one configuration: the compliance frame in the end
/// effector's (constant) and the tcp offset (compliance_ref_link to the
/// compliance point).
class Frames {
 public:
  Frames() = default;
  /// ee_to_compliance: the compliance frame in the end effector's;
  /// tcp_offset: the compliance point in compliance_ref_link.
  Frames(const Rigid& ee_to_compliance, const Rigid& tcp_offset) noexcept
      : ee_to_compliance_(ee_to_compliance), tcp_offset_(tcp_offset) {}

  /// The engine's target (the compliance frame in the base) of an end
  /// effector target given in a frame that is base_from_frame in the base.
  fdcc_pose compliance_target(const Rigid& base_from_frame, const fdcc_pose& ee_target) const noexcept;

  /// The end effector's pose and twist from the compliance frame's
  /// (v_ee = v_c + w x (p_ee - p_c)).
  EndEffector end_effector(const fdcc_pose& compliance, const double twist[6]) const noexcept;

  /// A wrench at the compliance point in base axes (the state's) moved to
  /// compliance_ref_link's origin, in its axes: what a WrenchStamped in
  /// that frame says.
  std::array<double, 6> in_link(const fdcc_pose& compliance, const double wrench[6]) const noexcept;

 private:
  Rigid ee_to_compliance_;
  Rigid tcp_offset_;
};

}  // namespace fdcc_bridge
