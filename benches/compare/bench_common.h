// bench_common.h: what the side-by-side benchmark programs share: the
// synthetic chains, file reading, timing and callgrind markers.
#pragma once

#include <valgrind/callgrind.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace bench {

/// A serial chain of n revolute joints with 1 kg, 0.1 m links whose axes
/// turn by 90 degrees from joint to joint (so no two neighbours are
/// parallel), ending in tool0 -> sensor_link -> tcp as the robots of robots/.
inline std::string synthetic_chain_urdf(int n) {
  std::ostringstream u;
  u << "<?xml version=\"1.0\"?>\n<robot name=\"chain" << n << "\">\n  <link name=\"base_link\"/>\n";
  std::string parent = "base_link";
  for (int i = 1; i <= n; ++i) {
    const std::string link = "link" + std::to_string(i);
    const char* rpy = (i % 3 == 1) ? "0 0 0" : (i % 3 == 2) ? "1.5708 0 0" : "0 1.5708 0";
    u << "  <joint name=\"joint" << i << "\" type=\"revolute\">\n"
      << "    <parent link=\"" << parent << "\"/>\n    <child link=\"" << link << "\"/>\n"
      << "    <origin xyz=\"0 0 " << (i == 1 ? 0.0 : 0.1) << "\" rpy=\"" << rpy << "\"/>\n"
      << "    <axis xyz=\"0 0 1\"/>\n"
      << "    <limit lower=\"-6.28\" upper=\"6.28\" effort=\"100\" velocity=\"3.14\"/>\n  </joint>\n"
      << "  <link name=\"" << link << "\">\n    <inertial>\n      <origin xyz=\"0 0 0.05\"/>\n"
      << "      <mass value=\"1.0\"/>\n"
      << "      <inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.0005\"/>\n"
      << "    </inertial>\n  </link>\n";
    parent = link;
  }
  u << "  <joint name=\"tool0_joint\" type=\"fixed\"><parent link=\"" << parent
    << "\"/><child link=\"tool0\"/><origin xyz=\"0 0 0.1\"/></joint>\n  <link name=\"tool0\"/>\n"
    << "  <joint name=\"sensor_joint\" type=\"fixed\"><parent link=\"tool0\"/><child link=\"sensor_link\"/>"
    << "<origin xyz=\"0 0 0.04\"/></joint>\n  <link name=\"sensor_link\"/>\n"
    << "  <joint name=\"tcp_joint\" type=\"fixed\"><parent link=\"sensor_link\"/><child link=\"tcp\"/>"
    << "<origin xyz=\"0 0 0.15\"/></joint>\n  <link name=\"tcp\"/>\n</robot>\n";
  return u.str();
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A joint configuration away from singularities for any n.
inline std::vector<double> start_configuration(std::size_t n) {
  static const double q6[6] = {0.3, -1.2, 1.5, -1.9, -1.57, 0.2};
  std::vector<double> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = n == 6 ? q6[i] : 0.2 + 0.05 * static_cast<double>(i % 7);
  return q;
}

/// Median over 21 runs of the time per call of f (ns), each run `calls` calls.
template <typename F>
double median_ns(F&& f, int calls) {
  std::vector<double> runs;
  for (int r = 0; r < 21; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) f();
    const auto t1 = std::chrono::steady_clock::now();
    runs.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / calls);
  }
  std::sort(runs.begin(), runs.end());
  return runs[runs.size() / 2];
}

/// Runs f n times with callgrind collecting only those instructions
/// (valgrind --tool=callgrind --instr-atstart=no).
template <typename F>
void counted(F&& f, long n) {
  CALLGRIND_START_INSTRUMENTATION;
  for (long i = 0; i < n; ++i) f();
  CALLGRIND_STOP_INSTRUMENTATION;
}

/// Calls per timing run so that one run lasts about a millisecond or more.
inline int calls_for(std::size_t dof) { return dof <= 12 ? 2000 : 400; }

}  // namespace bench
