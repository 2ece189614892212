// pinocchio_bench: Pinocchio's best FDCC-style step on a chain from
// base_link to tcp: joint Jacobians (with FK), the tcp frame Jacobian, CRBA,
// Cholesky factorisation and solve of H qdd = J^T w, Euler integration, the
// tcp placement. Built only when Pinocchio is found (benches/compare/run.sh
// installs the PyPI wheel `pin`, which ships libpinocchio with headers and
// CMake files, into a virtual environment outside the repository). Kept
// apart from compare_bench: the wheel brings its own Eigen.
//
//   pinocchio_bench time URDF       "time pinocchio NS"
//   pinocchio_bench count URDF N    N steps with callgrind collecting only them
#include <pinocchio/algorithm/cholesky.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_common.h"

namespace {

class PinocchioStep {
 public:
  explicit PinocchioStep(const std::string& urdf) {
    pinocchio::urdf::buildModelFromXML(urdf, model_);
    data_ = pinocchio::Data(model_);
    tcp_ = model_.getFrameId("tcp");
    const std::vector<double> q0 = bench::start_configuration(static_cast<std::size_t>(model_.nv));
    q_ = Eigen::Map<const Eigen::VectorXd>(q0.data(), model_.nq);
    qd_ = Eigen::VectorXd::Zero(model_.nv);
    tau_ = Eigen::VectorXd::Zero(model_.nv);
    j_ = pinocchio::Data::Matrix6x::Zero(6, model_.nv);
    wrench_ << 2.0, -1.0, 3.0, 0.1, 0.0, -0.1;
  }
  void step() {
    const double dt = 0.001;
    pinocchio::computeJointJacobians(model_, data_, q_);
    pinocchio::getFrameJacobian(model_, data_, tcp_, pinocchio::LOCAL_WORLD_ALIGNED, j_);
    pinocchio::crba(model_, data_, q_, pinocchio::Convention::WORLD);
    pinocchio::cholesky::decompose(model_, data_);
    tau_.noalias() = j_.transpose() * wrench_;
    pinocchio::cholesky::solve(model_, data_, tau_);
    qd_ += tau_ * dt;
    q_ += qd_ * dt;
    pinocchio::updateFramePlacement(model_, data_, tcp_);
  }
  double probe() const { return data_.oMf[tcp_].translation()[0]; }
  int dof() const { return model_.nv; }

 private:
  pinocchio::Model model_;
  pinocchio::Data data_;
  pinocchio::FrameIndex tcp_ = 0;
  Eigen::VectorXd q_, qd_, tau_;
  pinocchio::Data::Matrix6x j_;
  Eigen::Matrix<double, 6, 1> wrench_;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "time" && argc == 3) {
    PinocchioStep p(bench::read_file(argv[2]));
    std::printf("time pinocchio %.1f\n",
                bench::median_ns([&] { p.step(); }, bench::calls_for(static_cast<std::size_t>(p.dof()))));
    return p.probe() > 1e300;
  }
  if (mode == "count" && argc == 4) {
    PinocchioStep p(bench::read_file(argv[2]));
    bench::counted([&] { p.step(); }, std::atol(argv[3]));
    return p.probe() > 1e300;
  }
  std::fprintf(stderr, "usage: %s time URDF | count URDF N\n", argv[0]);
  return 2;
}
