// ur10.h: the bridge tests' arm, robots/ur10.urdf from base_link to tcp.
#pragma once

#include <fdcc/fdcc.hpp>

#include <fstream>
#include <sstream>

namespace fdcc_bridge_test {

inline fdcc::Model ur10() {
  std::ifstream f(FDCC_ROBOTS_DIR "/ur10.urdf");
  std::stringstream urdf;
  urdf << f.rdbuf();
  return fdcc::Model::from_urdf(urdf.str(), "base_link", "tcp");
}

}  // namespace fdcc_bridge_test
