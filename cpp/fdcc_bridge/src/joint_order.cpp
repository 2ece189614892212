#include "fdcc_bridge/joint_order.h"

#include <algorithm>

namespace fdcc_bridge {

JointOrder::JointOrder(const std::vector<std::string>& driver, const std::vector<std::string>& chain) {
  for (const std::string& joint : driver) {
    const auto found = std::find(chain.begin(), chain.end(), joint);
    if (found == chain.end()) throw JointOrderError("'" + joint + "' is not on the chain");
    const auto index = static_cast<std::size_t>(found - chain.begin());
    if (std::find(chain_index_.begin(), chain_index_.end(), index) != chain_index_.end()) {
      throw JointOrderError("names '" + joint + "' twice");
    }
    chain_index_.push_back(index);
  }
  for (const std::string& joint : chain) {
    if (std::find(driver.begin(), driver.end(), joint) == driver.end()) {
      throw JointOrderError("misses '" + joint + "'");
    }
  }
}

void JointOrder::to_chain(const double* driver, double* chain) const noexcept {
  for (std::size_t k = 0; k < chain_index_.size(); ++k) chain[chain_index_[k]] = driver[k];
}

void JointOrder::to_driver(const double* chain, double* driver) const noexcept {
  if (driver == nullptr) return;
  for (std::size_t k = 0; k < chain_index_.size(); ++k) driver[k] = chain[chain_index_[k]];
}

}  // namespace fdcc_bridge
