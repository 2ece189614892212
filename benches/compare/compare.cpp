// Side-by-side cost of one FDCC internal step on the UR10: fdcc through its
// C ABI, and the step as the FZI cartesian_controllers do it with Orocos KDL
// (JntToMass, inverse, Jacobian, Euler, FK, FK velocity). A benchmark: it
// measures and prints, it never fails on a slow machine.
//
//   compare_bench <ur10.urdf>               ns per step (median of 21 runs)
//   compare_bench <ur10.urdf> count WHICH N run N steps of WHICH (fdcc | kdl)
//                                           for valgrind --tool=callgrind
//
// benches/compare/run.sh prints both, with instructions per step from two
// callgrind runs (N = 1000 and 2000, the difference divided by 1000).
#include <fdcc/fdcc.h>

#include <Eigen/Dense>
#include <console_bridge/console.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainfksolvervel_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

const double kQ0[6] = {0.3, -1.2, 1.5, -1.9, -1.57, 0.2};

// The FZI-style solver step on a KDL chain.
class KdlStep {
 public:
  explicit KdlStep(const KDL::Chain& chain)
      : n_(chain.getNrOfJoints()),
        mass_(chain, KDL::Vector::Zero()),
        jac_(chain),
        fk_(chain),
        fk_vel_(chain),
        q_(n_),
        qd_(n_),
        h_(n_),
        j_(n_) {
    for (unsigned i = 0; i < n_; ++i) q_(i) = kQ0[i % 6];
  }
  void step(const Eigen::Matrix<double, 6, 1>& wrench, double dt) {
    mass_.JntToMass(q_, h_);
    jac_.JntToJac(q_, j_);
    const Eigen::VectorXd qdd = h_.data.inverse() * j_.data.transpose() * wrench;
    q_.data += qd_.data * dt;
    qd_.data += qdd * dt;
    qd_.data *= 0.9;  // the FZI solver's global damping
    fk_.JntToCart(q_, pose_);
    KDL::JntArrayVel qv(q_, qd_);
    fk_vel_.JntToCart(qv, twist_);
  }
  double probe() const { return pose_.p.x() + twist_.p.v.x(); }

 private:
  unsigned n_;
  KDL::ChainDynParam mass_;
  KDL::ChainJntToJacSolver jac_;
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainFkSolverVel_recursive fk_vel_;
  KDL::JntArray q_, qd_;
  KDL::JntSpaceInertiaMatrix h_;
  KDL::Jacobian j_;
  KDL::Frame pose_;
  KDL::FrameVel twist_;
};

struct Fdcc {
  fdcc_model* model = nullptr;
  fdcc_controller* ctrl = nullptr;
  double q[6];
  fdcc_wrench push = {{2.0, -1.0, 3.0}, {0.1, 0.0, -0.1}};
  explicit Fdcc(const std::string& urdf) {
    fdcc_params p = fdcc_params_default();
    if (fdcc_model_from_urdf(urdf.c_str(), "base_link", "tcp", &model) != FDCC_OK ||
        fdcc_controller_new(model, "tcp", "sensor_link", &p, &ctrl) != FDCC_OK) {
      std::fprintf(stderr, "fdcc: %s\n", fdcc_last_error());
      std::exit(2);
    }
    std::copy(kQ0, kQ0 + 6, q);
    fdcc_controller_reset(ctrl, q, 6);
  }
  ~Fdcc() {
    fdcc_controller_free(ctrl);
    fdcc_model_free(model);
  }
  // `steps` internal steps per update (the period spans them at 1 kHz).
  void update(int steps) {
    double cmd[6];
    fdcc_controller_update(ctrl, q, 6, &push, 0.001 * steps, cmd, nullptr);
  }
};

template <typename F>
double median_ns(F&& f, int iterations, int per_iteration) {
  std::vector<double> runs;
  for (int r = 0; r < 21; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < iterations; ++i) f();
    const auto t1 = std::chrono::steady_clock::now();
    runs.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / (iterations * per_iteration));
  }
  std::sort(runs.begin(), runs.end());
  return runs[runs.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s ur10.urdf [count fdcc|kdl N]\n", argv[0]);
    return 2;
  }
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  std::ifstream f(argv[1]);
  std::stringstream s;
  s << f.rdbuf();
  const std::string urdf = s.str();
  KDL::Tree tree;
  KDL::Chain chain;
  if (!kdl_parser::treeFromString(urdf, tree) || !tree.getChain("base_link", "tcp", chain)) {
    std::fprintf(stderr, "kdl_parser failed on %s\n", argv[1]);
    return 2;
  }
  KdlStep kdl(chain);
  Fdcc ours(urdf);
  Eigen::Matrix<double, 6, 1> wrench;
  wrench << 2.0, -1.0, 3.0, 0.1, 0.0, -0.1;

  if (argc == 5 && std::strcmp(argv[2], "count") == 0) {
    const long n = std::atol(argv[4]);
    if (std::strcmp(argv[3], "kdl") == 0) {
      for (long i = 0; i < n; ++i) kdl.step(wrench, 0.001);
    } else {
      for (long i = 0; i < n / 8; ++i) ours.update(8);
    }
    std::printf("%g\n", kdl.probe() + ours.q[0]);
    return 0;
  }
  const double kdl_ns = median_ns([&] { kdl.step(wrench, 0.001); }, 2000, 1);
  const double fdcc_1 = median_ns([&] { ours.update(1); }, 2000, 1);
  const double fdcc_8 = median_ns([&] { ours.update(8); }, 500, 8);
  std::printf("UR10, one internal step (median of 21 runs, ns):\n");
  std::printf("  KDL, FZI-style (JntToMass, inverse, Jacobian, FK, FK velocity): %8.0f\n", kdl_ns);
  std::printf("  fdcc C ABI, 8 steps per update (125 Hz cycle), per step:       %8.0f   KDL / fdcc = %.1f\n", fdcc_8,
              kdl_ns / fdcc_8);
  std::printf("  fdcc C ABI, 1 step per update (incl. per-update state):         %8.0f\n", fdcc_1);
  return 0;
}
