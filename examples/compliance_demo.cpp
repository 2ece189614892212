// compliance_demo.cpp: the FDCC controller from C++ (fdcc.hpp) on a
// simulated KUKA KR16 at 83.3 Hz: a target 50 mm down, then a 20 N push
// along x for one second. Exits 0 if the target is reached and the push
// yielded to.
//
//   compliance_demo_cpp [path/to/kr16.urdf]
#include <fdcc/fdcc.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "robots/kr16.urdf";
  std::ifstream file(path);
  if (!file) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    return 1;
  }
  std::stringstream urdf;
  urdf << file.rdbuf();
  try {
    const fdcc::Model model = fdcc::Model::from_urdf(urdf.str(), "base_link", "tcp");
    fdcc::Controller ctrl(model, "tcp", "sensor_link");
    std::printf("libfdcc %s, %zu joints:", fdcc::version().c_str(), model.dof());
    for (const auto& name : model.joint_names()) std::printf(" %s", name.c_str());
    std::printf("\n");

    std::vector<double> q_meas = {0.2, 0.3, -0.3, 0.1, 0.8, 0.1};
    std::vector<double> q_cmd(q_meas.size());
    const double period = 1.0 / 83.3;
    if (ctrl.reset(q_meas.data()) != FDCC_OK) throw fdcc::Error(fdcc_last_status(), fdcc_last_error());
    const fdcc_state start = ctrl.state();
    fdcc_pose target = start.pose;
    target.position[2] -= 0.05;
    if (ctrl.set_target_pose(target) != FDCC_OK) throw fdcc::Error(fdcc_last_status(), fdcc_last_error());

    double x_pushed = 0.0;
    fdcc_state state = start;
    for (int k = 0; k < 500; ++k) {
      const double t = k * period;
      fdcc_wrench push{};
      if (t >= 3.0 && t < 4.0) {
        // 20 N along base x, seen in the sensor frame: R^T f.
        const fdcc_pose s = model.link_pose("sensor_link", q_meas);
        const double x = s.orientation[0], y = s.orientation[1], z = s.orientation[2], w = s.orientation[3];
        const double f = 20.0;
        push.force[0] = f * (1 - 2 * (y * y + z * z));
        push.force[1] = f * 2 * (x * y - z * w);
        push.force[2] = f * 2 * (x * z + y * w);
      }
      // The real-time call: noexcept, returns the status; hold on error.
      if (ctrl.update(q_meas.data(), push, period, q_cmd.data()) != FDCC_OK) {
        std::fprintf(stderr, "update: %s\n", fdcc_last_error());
        return 1;
      }
      q_meas = q_cmd;  // an ideal position controller
      state = ctrl.state();
      if (std::fabs(t - 3.99) < period / 2) x_pushed = state.pose.position[0] - start.pose.position[0];
      if (k % 42 == 0) {
        std::printf("t %5.2f s  dx %7.2f  dz %7.2f mm\n", t, 1e3 * (state.pose.position[0] - start.pose.position[0]),
                    1e3 * (state.pose.position[2] - start.pose.position[2]));
      }
    }
    const bool ok = std::fabs(state.pose.position[2] - target.position[2]) < 1e-3 && x_pushed > 0.02;
    std::printf("target reached: %s; yielded %.1f mm to the 20 N push\n", ok ? "yes" : "NO", 1e3 * x_pushed);
    return ok ? 0 : 1;
  } catch (const fdcc::Error& e) {
    std::fprintf(stderr, "fdcc error %d: %s\n", e.status(), e.what());
    return 1;
  }
}
