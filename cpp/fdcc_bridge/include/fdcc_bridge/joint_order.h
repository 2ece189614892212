// joint_order.h: the joints in a driver's order against the engine's chain.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace fdcc_bridge {

/// A joint list that is not the chain's joints in some order: what() says
/// which joint ("'elbow' is not on the chain", "misses 'wrist_3'").
class JointOrderError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The permutation between a driver's joint order (a ros_control joint
/// list, a joint_states message's names) and the engine's chain order.
class JointOrder {
 public:
  JointOrder() = default;

  /// driver: the joint names in the driver's order; chain: the engine's
  /// (fdcc::Model::joint_names()). Every chain joint must be named once
  /// and nothing else; throws JointOrderError otherwise. Not real-time
  /// safe.
  JointOrder(const std::vector<std::string>& driver, const std::vector<std::string>& chain);

  std::size_t size() const noexcept { return chain_index_.size(); }

  /// The chain position of the driver's joint k.
  std::size_t chain_index(std::size_t k) const noexcept { return chain_index_[k]; }

  /// driver order -> chain order (size() values each). Real-time safe.
  void to_chain(const double* driver, double* chain) const noexcept;

  /// chain order -> driver order; a null `driver` is skipped. Real-time
  /// safe.
  void to_driver(const double* chain, double* driver) const noexcept;

 private:
  std::vector<std::size_t> chain_index_;  // chain_index_[k]: chain position of driver joint k
};

}  // namespace fdcc_bridge
