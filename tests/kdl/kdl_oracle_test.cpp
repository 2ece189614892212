// The KDL oracle (docs/architecture.md, Tests): the engine, through the C ABI, against Orocos
// KDL built by kdl_parser from the same URDF, on seeded random states within
// the joint limits: tip pose, Jacobian, joint-space inertia, inverse and
// forward dynamics with gravity, the virtual model's forward dynamics, and
// one full FDCC step against an independent implementation of eqs. 2-16
// written here with KDL and Eigen.
//
// Conventions that differ on purpose, converted here (never by loosening a
// tolerance): KDL's external wrenches are per segment, in the segment's
// frame with the moment about its origin; ours are one wrench in base axes at
// a frame origin. Orientations cross the ABI as quaternions (x, y, z, w).
#include <fdcc/fdcc.h>

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <console_bridge/console.h>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr int kStates = 200;
constexpr double kRelTol = 1e-9;
constexpr double kPi = 3.14159265358979323846;

struct Robot {
  std::string name, file, base, tip;
};

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<Robot> robots() {
  const std::string ours = FDCC_SOURCE_DIR;
  std::vector<Robot> r = {
      {"ur10", ours + "/robots/ur10.urdf", "base_link", "tcp"},
      {"lwa4p", ours + "/robots/lwa4p.urdf", "base_link", "tcp"},
      {"kr16", ours + "/robots/kr16.urdf", "base_link", "tcp"},
      {"arm7", ours + "/tests/urdf/arm7.urdf", "base_link", "tcp"},
      {"tricky", ours + "/tests/urdf/tricky.urdf", "world", "tool"},
      {"tricky_inner", ours + "/tests/urdf/tricky.urdf", "carriage", "rod"},
  };
  const char* data = std::getenv("FDCC_ROBOT_DATA");
  if (data != nullptr && *data != '\0') {
    const std::string d = data;
    const std::vector<Robot> third = {
        {"erd/ur5", d + "/ur_description/urdf/ur5_robot.urdf", "world", "tool0"},
        {"erd/ur10", d + "/ur_description/urdf/ur10_robot.urdf", "world", "tool0"},
        {"erd/ur3", d + "/ur_description/urdf/ur3_robot.urdf", "world", "tool0"},
        {"erd/panda", d + "/panda_description/urdf/panda.urdf", "panda_link0", "panda_hand_tcp"},
        {"erd/panda_finger", d + "/panda_description/urdf/panda.urdf", "panda_link0", "panda_leftfinger"},
        {"erd/kinova", d + "/kinova_description/robots/kinova.urdf", "base", "j2s6s200_end_effector"},
        {"erd/z1", d + "/z1_description/urdf/z1.urdf", "world", "gripperMover"},
        {"erd/xarm7", d + "/xarm_description/urdf/xarm7.urdf", "world", "link_eef"},
        {"erd/so101", d + "/so_arm_description/urdf/so101.urdf", "base_link", "gripper_frame_link"},
        {"erd/talos_left_arm", d + "/talos_data/robots/talos_left_arm.urdf", "arm_left_1_link",
         "gripper_left_fingertip_1_link"},
    };
    r.insert(r.end(), third.begin(), third.end());
  }
  return r;
}

// Position limits (+-pi where none) and velocity limits (inf where none)
// of the chain's moving joints, from urdfdom.
void read_limits(const std::string& xml, const KDL::Chain& chain, std::vector<std::pair<double, double>>* lim,
                 std::vector<double>* vmax, std::vector<bool>* limited_out) {
  const auto model = urdf::parseURDF(xml);
  for (const auto& seg : chain.segments) {
    if (seg.getJoint().getType() == KDL::Joint::None) continue;
    const auto j = model->getJoint(seg.getJoint().getName());
    const bool limited = j && j->limits;
    double lo = -kPi, hi = kPi;
    const bool positions = limited && j->type != urdf::Joint::CONTINUOUS && j->limits->lower < j->limits->upper;
    if (positions) {
      lo = j->limits->lower;
      hi = j->limits->upper;
    }
    lim->emplace_back(lo, hi);
    limited_out->push_back(positions);
    vmax->push_back(limited && j->limits->velocity > 0 ? j->limits->velocity
                                                       : std::numeric_limits<double>::infinity());
  }
}

struct Loaded {
  std::string xml;
  KDL::Chain chain;
  fdcc_model* model = nullptr;
  std::vector<std::pair<double, double>> lim;
  std::vector<double> vmax;
  std::vector<bool> limited;  // has position limits
  ~Loaded() { fdcc_model_free(model); }
};

bool load(const Robot& r, Loaded* out) {
  out->xml = read(r.file);
  if (out->xml.empty()) {
    ADD_FAILURE() << r.name << ": cannot read " << r.file;
    return false;
  }
  KDL::Tree tree;
  if (!kdl_parser::treeFromString(out->xml, tree) || !tree.getChain(r.base, r.tip, out->chain)) {
    ADD_FAILURE() << r.name << ": kdl_parser cannot build the chain";
    return false;
  }
  if (fdcc_model_from_urdf(out->xml.c_str(), r.base.c_str(), r.tip.c_str(), &out->model) != FDCC_OK) {
    ADD_FAILURE() << r.name << ": fdcc: " << fdcc_last_error();
    return false;
  }
  size_t n = 0;
  fdcc_model_dof(out->model, &n);
  EXPECT_EQ(n, out->chain.getNrOfJoints()) << r.name;
  read_limits(out->xml, out->chain, &out->lim, &out->vmax, &out->limited);
  return n == out->chain.getNrOfJoints();
}

// Tracks the worst relative error of one quantity for the report.
struct Worst {
  double error = 0.0;
  std::string where;
  void add(double ours, double kdl, double scale, const std::string& ctx) {
    const double e = std::abs(ours - kdl) / std::max(1.0, scale);
    if (e > error) {
      error = e;
      where = ctx;
    }
  }
};
std::map<std::string, Worst>& report() {
  static std::map<std::string, Worst> r;
  return r;
}

std::string state_text(const std::string& robot, const std::vector<double>& q) {
  std::ostringstream s;
  s.precision(17);
  s << robot << " q = [";
  for (size_t i = 0; i < q.size(); ++i) s << (i ? ", " : "") << q[i];
  s << "]";
  return s.str();
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// Compares element by element; on failure reports the robot, the state and the worst element.
void compare(const std::string& what, const std::vector<double>& ours, const std::vector<double>& kdl,
             const std::string& ctx) {
  ASSERT_EQ(ours.size(), kdl.size());
  const double scale = max_abs(kdl);
  size_t worst = 0;
  double worst_e = -1;
  for (size_t i = 0; i < ours.size(); ++i) {
    const double e = std::abs(ours[i] - kdl[i]);
    if (e > worst_e) {
      worst_e = e;
      worst = i;
    }
    report()[what].add(ours[i], kdl[i], scale, ctx);
  }
  EXPECT_LE(worst_e, kRelTol * std::max(1.0, scale))
      << what << " differs at " << ctx << ": element " << worst << " fdcc " << ours[worst] << " KDL " << kdl[worst];
}

std::vector<double> rotation_of(const double q[4]) {
  const Eigen::Quaterniond e(q[3], q[0], q[1], q[2]);
  const Eigen::Matrix3d r = e.toRotationMatrix();
  return {r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)};
}

std::vector<double> rotation_of(const KDL::Rotation& m) {
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
}

KDL::JntArray to_kdl(const std::vector<double>& v) {
  KDL::JntArray a(v.size());
  for (size_t i = 0; i < v.size(); ++i) a(i) = v[i];
  return a;
}

std::vector<double> from_kdl(const KDL::JntArray& a) {
  return std::vector<double>(a.data.data(), a.data.data() + a.rows());
}

struct Sampler {
  std::mt19937_64 rng;
  explicit Sampler(const std::string& seed) : rng(std::hash<std::string>{}(seed)) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  std::vector<double> joints(const std::vector<std::pair<double, double>>& lim) {
    std::vector<double> q;
    for (const auto& l : lim) q.push_back(uniform(l.first, l.second));
    return q;
  }
  std::vector<double> vec(size_t n, double s) {
    std::vector<double> v;
    for (size_t i = 0; i < n; ++i) v.push_back(uniform(-s, s));
    return v;
  }
};

TEST(KdlOracle, RigidBodyAlgorithmsOnEveryRobot) {
  const double g[3] = {0.0, 0.0, -9.81};
  for (const Robot& r : robots()) {
    Loaded l;
    if (!load(r, &l)) continue;
    const size_t n = l.chain.getNrOfJoints();
    KDL::ChainFkSolverPos_recursive fk(l.chain);
    KDL::ChainJntToJacSolver jac(l.chain);
    KDL::ChainDynParam dyn(l.chain, KDL::Vector(g[0], g[1], g[2]));
    KDL::ChainIdSolver_RNE id(l.chain, KDL::Vector(g[0], g[1], g[2]));
    KDL::ChainFdSolver_RNE fd(l.chain, KDL::Vector(g[0], g[1], g[2]));
    const KDL::Wrenches no_wrench(l.chain.getNrOfSegments(), KDL::Wrench::Zero());
    Sampler s(r.name);
    for (int k = 0; k < kStates; ++k) {
      const std::vector<double> q = s.joints(l.lim), qd = s.vec(n, 2.0), qdd = s.vec(n, 5.0), tau = s.vec(n, 20.0);
      const std::string ctx = state_text(r.name, q);
      const KDL::JntArray kq = to_kdl(q), kqd = to_kdl(qd);

      fdcc_pose pose{};
      ASSERT_EQ(fdcc_model_forward_kinematics(l.model, q.data(), n, &pose), FDCC_OK) << fdcc_last_error();
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(kq, f), 0);
      compare("tip position", {pose.position[0], pose.position[1], pose.position[2]}, {f.p.x(), f.p.y(), f.p.z()}, ctx);
      compare("tip orientation", rotation_of(pose.orientation), rotation_of(f.M), ctx);

      std::vector<double> j(6 * n);
      ASSERT_EQ(fdcc_model_jacobian(l.model, q.data(), n, j.data()), FDCC_OK);
      KDL::Jacobian kj(n);
      ASSERT_GE(jac.JntToJac(kq, kj), 0);
      std::vector<double> kjv(6 * n);
      for (size_t c = 0; c < n; ++c)
        for (size_t row = 0; row < 6; ++row) kjv[6 * c + row] = kj(row, c);
      compare("jacobian", j, kjv, ctx);

      std::vector<double> h(n * n);
      ASSERT_EQ(fdcc_model_mass_matrix(l.model, q.data(), n, h.data()), FDCC_OK);
      KDL::JntSpaceInertiaMatrix kh(n);
      ASSERT_GE(dyn.JntToMass(kq, kh), 0);
      std::vector<double> khv(n * n);
      for (size_t c = 0; c < n; ++c)
        for (size_t row = 0; row < n; ++row) khv[n * c + row] = kh(row, c);
      compare("mass matrix", h, khv, ctx);

      std::vector<double> t(n);
      ASSERT_EQ(fdcc_model_inverse_dynamics(l.model, q.data(), qd.data(), qdd.data(), g, n, t.data()), FDCC_OK);
      KDL::JntArray kt(n);
      ASSERT_GE(id.CartToJnt(kq, kqd, to_kdl(qdd), no_wrench, kt), 0);
      compare("inverse dynamics", t, from_kdl(kt), ctx);

      std::vector<double> a(n);
      ASSERT_EQ(fdcc_model_forward_dynamics(l.model, q.data(), qd.data(), tau.data(), g, n, a.data()), FDCC_OK);
      KDL::JntArray ka(n);
      ASSERT_GE(fd.CartToJnt(kq, kqd, to_kdl(tau), no_wrench, ka), 0);
      compare("forward dynamics", a, from_kdl(ka), ctx);
    }
  }
}

// Parameters of one oracle case.
struct Case {
  std::string name;
  fdcc_params p;
};

std::vector<Case> param_cases() {
  std::vector<Case> cases;
  fdcc_params p = fdcc_params_default();
  cases.push_back({"default", p});
  p.exact_force_control = 1;
  cases.push_back({"exact_force_control", p});
  fdcc_params q = fdcc_params_default();
  q.hand_frame_control = 0;
  q.tool_mass = 0.8;
  q.tool_com[0] = 0.01;
  q.tool_com[2] = 0.05;
  q.pd_d[0] = 0.01;
  q.pd_d[4] = 0.02;
  cases.push_back({"base_frame_tool_and_d_gain", q});
  fdcc_params u = fdcc_params_default();
  // Non-uniform gains with a non-diagonal inertia: the implicit inertia
  // k_p (I + dt K) is then not symmetric.
  const double kp[6] = {0.7, 1.3, 0.9, 1.6, 0.5, 1.1};
  const double c[6] = {800, 300, 450, 50, 20, 35};
  const double d[6] = {200, 350, 280, 60, 40, 90};
  for (int i = 0; i < 6; ++i) {
    u.pd_p[i] = kp[i];
    u.stiffness[i] = c[i];
    u.damping[i] = d[i];
  }
  const double inertia[6] = {0.05, 0.06, 0.04, 0.004, -0.003, 0.002};
  std::copy(inertia, inertia + 6, u.end_effector_inertia);
  u.end_effector_mass = 2.5;
  u.link_mass = 0.03;
  u.exact_force_control = 1;
  cases.push_back({"asymmetric_gains", u});
  fdcc_params b = fdcc_params_default();
  b.max_joint_acceleration = 8.0;  // the braking curve near the limits
  cases.push_back({"acceleration_limit", b});
  fdcc_params n = fdcc_params_default();
  n.nullspace_stiffness = 2.0;  // the posture spring (acts on chains of more than six joints)
  n.nullspace_damping = 0.3;
  cases.push_back({"posture", n});
  return cases;
}

// A chain whose inertias are the virtual model's (the paper's Section III): link_mass with
// rotational inertia link_mass r^2 (r = 1 cm) at every moving segment's
// origin, and the end-effector inertia at the compliance link's origin.
KDL::Chain virtual_chain(const KDL::Chain& chain, const std::string& compliance, const fdcc_params& p) {
  const double r2 = 0.01 * 0.01;
  KDL::Chain out;
  for (const auto& seg : chain.segments) {
    KDL::RigidBodyInertia inertia = KDL::RigidBodyInertia::Zero();
    if (seg.getJoint().getType() != KDL::Joint::None) {
      const double i = p.link_mass * r2;
      inertia = KDL::RigidBodyInertia(p.link_mass, KDL::Vector::Zero(), KDL::RotationalInertia(i, i, i, 0, 0, 0));
    }
    if (seg.getName() == compliance) {
      const double* t = p.end_effector_inertia;
      inertia = inertia + KDL::RigidBodyInertia(p.end_effector_mass, KDL::Vector::Zero(),
                                                KDL::RotationalInertia(t[0], t[1], t[2], t[3], t[4], t[5]));
    }
    out.addSegment(KDL::Segment(seg.getName(), seg.getJoint(), seg.getFrameToTip(), inertia));
  }
  return out;
}

TEST(KdlOracle, VirtualModelForwardDynamics) {
  for (const Robot& r : robots()) {
    Loaded l;
    if (!load(r, &l)) continue;
    const size_t n = l.chain.getNrOfJoints();
    for (const Case& c : param_cases()) {
      const KDL::Chain vchain = virtual_chain(l.chain, r.tip, c.p);
      KDL::ChainFdSolver_RNE fd(vchain, KDL::Vector::Zero());
      KDL::ChainFkSolverPos_recursive fk(vchain);
      Sampler s(r.name + c.name);
      for (int k = 0; k < kStates / 4; ++k) {
        const std::vector<double> q = s.joints(l.lim), qd = s.vec(n, 1.0), tau = s.vec(n, 0.5);
        const std::vector<double> w = s.vec(6, 10.0);
        const fdcc_wrench wrench = {{w[0], w[1], w[2]}, {w[3], w[4], w[5]}};
        std::vector<double> a(n);
        ASSERT_EQ(fdcc_model_virtual_forward_dynamics(l.model, r.tip.c_str(), &c.p, q.data(), qd.data(), tau.data(),
                                                      &wrench, n, a.data()),
                  FDCC_OK)
            << fdcc_last_error();
        // KDL wants the wrench on the last segment in its own frame.
        KDL::Frame tip;
        ASSERT_GE(fk.JntToCart(to_kdl(q), tip), 0);
        KDL::Wrenches f_ext(vchain.getNrOfSegments(), KDL::Wrench::Zero());
        const KDL::Wrench in_base(KDL::Vector(w[0], w[1], w[2]), KDL::Vector(w[3], w[4], w[5]));
        f_ext.back() = tip.M.Inverse(in_base);
        KDL::JntArray ka(n);
        ASSERT_GE(fd.CartToJnt(to_kdl(q), to_kdl(qd), to_kdl(tau), f_ext, ka), 0);
        compare("virtual forward dynamics", a, from_kdl(ka), state_text(r.name + "/" + c.name, q));
      }
    }
  }
}

// --- One full FDCC internal step, written independently with KDL + Eigen ---

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

Eigen::Matrix3d eigen_rot(const KDL::Rotation& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
  return r;
}
Eigen::Vector3d eigen_vec(const KDL::Vector& v) { return {v.x(), v.y(), v.z()}; }

Mat6 blockdiag(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = a;
  m.bottomRightCorner<3, 3>() = b;
  return m;
}

Eigen::Vector3d without_parallel(const Eigen::Vector3d& v, const Eigen::Vector3d& d) {
  const double n2 = d.squaredNorm();
  return n2 > 0 ? Eigen::Vector3d(v - d * (v.dot(d) / n2)) : v;
}

// Near a singularity the engine fades the self-motion's curvature out
// (docs/architecture.md, "The posture spring"): by the smallest share of its
// length a row of the Jacobian keeps against the rows before it (compliance
// axes, the linear rows divided by the chain's reach: the largest distance
// of a joint's origin from the compliance point), against max(0.02, 4 dt
// |qd_n|); full from 2.5 times that.
double curvature_weight(const KDL::Chain& chain, const std::vector<double>& q, const Eigen::MatrixXd& J,
                        const Eigen::Matrix3d& R, const Eigen::VectorXd& qd_null, double dt) {
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::Frame tip;
  fk.JntToCart(to_kdl(q), tip);
  double reach = 0;
  KDL::Frame f = KDL::Frame::Identity();
  size_t j = 0;
  for (const auto& seg : chain.segments) {
    if (seg.getJoint().getType() != KDL::Joint::Fixed) {
      reach = std::max(reach, (f * seg.getJoint().JointOrigin() - tip.p).Norm());
      f = f * seg.pose(q[j++]);
    } else {
      f = f * seg.pose(0.0);
    }
  }
  Eigen::MatrixXd a(6, J.cols());
  a.topRows<3>() = R.transpose() * J.topRows<3>() / reach;
  a.bottomRows<3>() = R.transpose() * J.bottomRows<3>();
  double kappa = 1;
  std::vector<Eigen::RowVectorXd> done;
  for (int r = 0; r < 6; ++r) {
    Eigen::RowVectorXd row = a.row(r);
    const double before = row.squaredNorm();
    for (const auto& u : done) row -= u.dot(row) * u;
    const double left = row.squaredNorm();
    if (left > 1e-18 * before && left > 0) {
      kappa = std::min(kappa, std::sqrt(left / before));
      done.push_back(row / std::sqrt(left));
    }
  }
  const double fade = std::max(0.02, 4 * dt * qd_null.norm());
  return std::clamp((kappa - fade) / (1.5 * fade), 0.0, 1.0);
}

struct StepInput {
  std::vector<double> q, qd, vmax;
  std::vector<double> rest;  // the posture spring's rest posture
  // The share of the self-motion's curvature the last step carried in the
  // velocity the dynamics see (zero from a fresh state).
  std::vector<double> carried;
  std::vector<std::pair<double, double>> lim;  // position limits (+-inf where none)
  KDL::Frame target;
  Vec6 sensor, target_wrench;  // sensor frame; compliance or base frame
};

// Eqs. 2-16 for one step of length dt from a fresh virtual state (no filter
// history): the net wrench, the PD, and (H + J^T R K M R^T J) qdd = ... solved
// with the joint-space matrices of KDL, then semi-implicit Euler.
void reference_step(const KDL::Chain& chain, const std::string& sensor_link, const fdcc_params& p, double dt,
                    const StepInput& in, std::vector<double>* q_out, std::vector<double>* qd_out,
                    std::vector<double>* carried_out = nullptr) {
  const size_t n = chain.getNrOfJoints();
  const KDL::Chain vchain = virtual_chain(chain, chain.segments.back().getName(), p);
  KDL::ChainFkSolverPos_recursive fk(vchain);
  KDL::Frame x;
  fk.JntToCart(to_kdl(in.q), x);
  KDL::Frame xs;
  for (int seg = 0; seg < static_cast<int>(vchain.getNrOfSegments()); ++seg) {
    if (vchain.getSegment(seg).getName() == sensor_link) fk.JntToCart(to_kdl(in.q), xs, seg + 1);
  }
  KDL::Jacobian kj(n);
  KDL::ChainJntToJacSolver(vchain).JntToJac(to_kdl(in.q), kj);
  const Eigen::MatrixXd J = kj.data;
  // qd: the rate the positions move at; the dynamics see qd plus the
  // carried curvature share.
  const Eigen::Map<const Eigen::VectorXd> qd(in.qd.data(), n);
  const Eigen::VectorXd carried =
      in.carried.empty() ? Eigen::VectorXd(Eigen::VectorXd::Zero(n)) : Eigen::Map<const Eigen::VectorXd>(in.carried.data(), n);
  const Eigen::VectorXd w = qd + carried;
  std::vector<double> w_v(w.data(), w.data() + n);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd Jpinv = J.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::MatrixXd null_projector = I - Jpinv * J;  // orthogonal, onto null(J)
  // The posture spring (chains of more than six joints): the dynamics run on
  // the joint velocities without their self-motion (the null-space part), so
  // its Coriolis and centrifugal terms do not reach the tool.
  const bool posture = p.nullspace_stiffness > 0 && n > 6;
  const Eigen::VectorXd qd_dyn = posture ? Eigen::VectorXd(w - null_projector * w) : Eigen::VectorXd(w);
  std::vector<double> qd_dyn_v(qd_dyn.data(), qd_dyn.data() + n);
  KDL::ChainJntToJacDotSolver jdot(vchain);
  jdot.setRepresentation(KDL::ChainJntToJacDotSolver::HYBRID);
  auto jdot_times = [&](const std::vector<double>& v) {
    KDL::Twist t;
    jdot.JntToJacDot(KDL::JntArrayVel(to_kdl(in.q), to_kdl(v)), t);
    Vec6 out;
    out << t.vel.x(), t.vel.y(), t.vel.z(), t.rot.x(), t.rot.y(), t.rot.z();
    return out;
  };
  const Vec6 jdot_qd = jdot_times(qd_dyn_v);
  KDL::ChainDynParam dyn(vchain, KDL::Vector::Zero());
  KDL::JntSpaceInertiaMatrix H(n);
  dyn.JntToMass(to_kdl(in.q), H);
  KDL::JntArray C(n);
  dyn.JntToCoriolis(to_kdl(in.q), to_kdl(qd_dyn_v), C);

  const Eigen::Matrix3d R = eigen_rot(x.M), Rs = eigen_rot(xs.M);
  const Mat6 R6 = blockdiag(R, R);
  const Vec6 twist = J * w;
  auto diag = [](const double* v) { return Vec6(Eigen::Map<const Vec6>(v)).asDiagonal().toDenseMatrix(); };
  // Eq. 2: spring on the pose error (rotation as the log of R_d R^T, base axes).
  Vec6 error;
  error.head<3>() = eigen_vec(in.target.p - x.p);
  const Eigen::AngleAxisd aa(eigen_rot(in.target.M) * R.transpose());
  error.tail<3>() = aa.angle() * aa.axis();
  Vec6 spring = R6 * diag(p.stiffness) * R6.transpose() * error;
  // Eq. 3, explicit share.
  const Vec6 damper = -R6 * diag(p.damping) * R6.transpose() * twist;
  // Admittance: tool weight out, then to the compliance point in base axes.
  const Eigen::Vector3d g = Rs.transpose() * Eigen::Vector3d(p.gravity[0], p.gravity[1], p.gravity[2]) * p.tool_mass;
  Vec6 s = in.sensor * (p.invert_sensor_wrench ? -1.0 : 1.0);
  s.head<3>() -= g;
  s.tail<3>() -= Eigen::Vector3d(p.tool_com[0], p.tool_com[1], p.tool_com[2]).cross(g);
  Vec6 sensor;
  sensor.head<3>() = Rs * s.head<3>();
  sensor.tail<3>() = Rs * s.tail<3>() + eigen_vec(xs.p - x.p).cross(Eigen::Vector3d(sensor.head<3>()));
  const Vec6 fd = p.hand_frame_control ? Vec6(R6 * in.target_wrench) : in.target_wrench;
  if (p.exact_force_control) {  // eqs. 9-12
    spring.head<3>() = without_parallel(spring.head<3>(), fd.head<3>());
    spring.tail<3>() = without_parallel(spring.tail<3>(), fd.tail<3>());
  }
  const Vec6 explicit_part = sensor + fd + spring + damper;
  // Eqs. 4, 13: F_c = k_p F_net + k_d dF_net/dt, F_net = E - (I + dt K) xdd,
  // xdd = J qdd + Jdot qd; a fresh state has no history, so the backward
  // difference of the xdd term is (xdd - 0) / dt.
  Mat6 M = blockdiag(Eigen::Matrix3d::Identity() * p.end_effector_mass, Eigen::Matrix3d::Zero());
  const double* t = p.end_effector_inertia;
  M.bottomRightCorner<3, 3>() << t[0], t[3], t[4], t[3], t[1], t[5], t[4], t[5], t[2];
  M += dt * diag(p.damping);
  Vec6 kp, kimp;
  for (int i = 0; i < 6; ++i) {
    kp(i) = p.pd_p[i] * p.error_scale;
    kimp(i) = kp(i) + p.pd_d[i] * p.error_scale / dt;
  }
  const Mat6 K = R6 * kimp.asDiagonal() * M * R6.transpose();
  // Joint damping tau = -d (qd + dt qdd) on every joint (Section III-B);
  // with the posture spring on the velocity without the self-motion (the
  // spring damps that, through its term below).
  const Eigen::MatrixXd A = H.data + J.transpose() * K * J + p.nullspace_damping * dt * I;
  const Eigen::VectorXd b =
      J.transpose() * (R6 * kp.asDiagonal() * R6.transpose() * explicit_part - K * jdot_qd) - C.data -
      p.nullspace_damping * qd_dyn;
  Eigen::VectorXd qdd = A.partialPivLu().solve(b);
  if (posture) {
    // The self-motion's curvature: the joints must accelerate by delta =
    // -J^+ (Jdot w - Jdot qd_dyn) for the tool not to follow its curved
    // path. Semi-implicit Euler would move the positions by all of it in
    // this step, the exact path by half: the positions' rate takes half of
    // it (and gives up the share the last step carried), the other half
    // is carried in the velocity the dynamics see next.
    const Eigen::VectorXd delta =
        -curvature_weight(vchain, in.q, J, R, null_projector * w, dt) * Jpinv * (jdot_times(w_v) - jdot_qd);
    qdd += 0.5 * delta + carried / dt;
    if (carried_out != nullptr) {
      carried_out->resize(n);
      for (size_t i = 0; i < n; ++i) (*carried_out)[i] = 0.5 * dt * delta(i);
    }
    // tau_p = -K (e + dt qd + dt^2 qdd) - d qd through Khatib's dynamically
    // consistent null-space projector N^T = 1 - J^T (J H^-1 J^T)^-1 J H^-1,
    // with H the step's whole implicit system matrix plus the spring's
    // implicit share K dt^2: the tool does not feel it.
    const double k = p.nullspace_stiffness;
    Eigen::VectorXd e(n);
    for (size_t i = 0; i < n; ++i) e(i) = in.q[i] - in.rest[i];
    const Eigen::VectorXd tau_p = -k * (e + dt * qd + dt * dt * qdd) - p.nullspace_damping * qd;
    const Eigen::MatrixXd Hp_inv = (A + k * dt * dt * I).inverse();
    const Eigen::MatrixXd lambda = (J * Hp_inv * J.transpose()).inverse();
    const Eigen::MatrixXd Nt = I - J.transpose() * lambda * J * Hp_inv;
    qdd += Hp_inv * Nt * tau_p;
  }
  // Step 8: semi-implicit Euler with the velocity limits (URDF and the
  // parameter cap), and the position limits as a braking curve: a step may
  // move at speed s towards a limit `room` away only while
  // s dt + s^2 / (2 a_max) <= room, the joint then still stopping in time at
  // a_max; faster, s is the root of that equation.
  q_out->resize(n);
  qd_out->resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double a_max = p.max_joint_acceleration;
    const double v_max = std::min(in.vmax[i], p.max_joint_velocity);
    const double a = std::clamp(qdd(i), -a_max, a_max);
    double v = std::clamp(in.qd[i] + a * dt, -v_max, v_max);
    const double room = std::max(0.0, v >= 0 ? in.lim[i].second - in.q[i] : in.q[i] - in.lim[i].first);
    const double s = std::abs(v);
    if (s * dt + s * s / (2 * a_max) > room) {
      // s^2 / (2 a) + s dt - room = 0
      const double braked = a_max * (std::sqrt(dt * dt + 2 * room / a_max) - dt);
      v = v >= 0 ? braked : -braked;
    }
    (*qd_out)[i] = v;
    (*q_out)[i] = in.q[i] + v * dt;
  }
}

TEST(KdlOracle, OneFullFdccStepMatchesAnIndependentImplementation) {
  // Redundant and non-redundant chains with a force-torque sensor link.
  std::vector<Robot> chains;
  for (const Robot& r : robots()) {
    if (r.name == "ur10" || r.name == "lwa4p" || r.name == "kr16" || r.name == "arm7") chains.push_back(r);
  }
  for (const Robot& r : chains) {
    Loaded l;
    if (!load(r, &l)) continue;
    const size_t n = l.chain.getNrOfJoints();
    for (const Case& c : param_cases()) {
      fdcc_controller* ctrl = nullptr;
      ASSERT_EQ(fdcc_controller_new(l.model, r.tip.c_str(), "sensor_link", &c.p, &ctrl), FDCC_OK) << fdcc_last_error();
      Sampler s(r.name + c.name + "step");
      const double dt = 1.0 / c.p.internal_rate;
      for (int k = 0; k < 40; ++k) {
        StepInput in;
        // Inside the limits by a margin, so that no limit acts in one step;
        // but every fourth state puts each joint with position limits close
        // to one, moving towards it, where the braking curve acts (with an
        // acceleration limit from the parameters).
        std::vector<std::pair<double, double>> inner;
        for (const auto& lim : l.lim) inner.emplace_back(lim.first + 0.1, lim.second - 0.1);
        in.q = s.joints(inner);
        in.qd = s.vec(n, 0.5);
        in.vmax = l.vmax;
        for (size_t i = 0; i < n; ++i) {
          const double inf = std::numeric_limits<double>::infinity();
          in.lim.push_back(l.limited[i] ? l.lim[i] : std::make_pair(-inf, inf));
        }
        const bool near = k % 4 == 3 && std::isfinite(c.p.max_joint_acceleration);
        for (size_t i = 0; near && i < n; ++i) {
          if (!l.limited[i]) continue;
          // As fast as a state that can still stop in time may be (what
          // set_state accepts), or a little slower.
          const double gap = s.uniform(1e-4, 0.02);
          const double speed = s.uniform(0.6, 1.0) * std::sqrt(2 * c.p.max_joint_acceleration * gap);
          const bool up = s.uniform(0, 1) < 0.5;
          in.q[i] = up ? l.lim[i].second - gap : l.lim[i].first + gap;
          in.qd[i] = up ? speed : -speed;
        }
        fdcc_pose here{};
        ASSERT_EQ(fdcc_model_forward_kinematics(l.model, in.q.data(), n, &here), FDCC_OK);
        KDL::Rotation rot = KDL::Rotation::Quaternion(here.orientation[0], here.orientation[1], here.orientation[2],
                                                      here.orientation[3]);
        rot = KDL::Rotation::RPY(s.uniform(-0.3, 0.3), s.uniform(-0.3, 0.3), s.uniform(-0.3, 0.3)) * rot;
        in.target = KDL::Frame(rot, KDL::Vector(here.position[0] + s.uniform(-0.05, 0.05),
                                               here.position[1] + s.uniform(-0.05, 0.05),
                                               here.position[2] + s.uniform(-0.05, 0.05)));
        const std::vector<double> sw = s.vec(6, 8.0), tw = s.vec(6, 6.0);
        in.sensor = Eigen::Map<const Vec6>(sw.data());
        in.target_wrench = Eigen::Map<const Vec6>(tw.data());
        if (k % 3 == 0) in.target_wrench.tail<3>().setZero();  // force only: eq. 12 untouched

        double qx, qy, qz, qw;
        in.target.M.GetQuaternion(qx, qy, qz, qw);
        const fdcc_pose target = {{in.target.p.x(), in.target.p.y(), in.target.p.z()}, {qx, qy, qz, qw}};
        const fdcc_wrench sensor = {{sw[0], sw[1], sw[2]}, {sw[3], sw[4], sw[5]}};
        const fdcc_wrench fd = {{in.target_wrench(0), in.target_wrench(1), in.target_wrench(2)},
                                {in.target_wrench(3), in.target_wrench(4), in.target_wrench(5)}};
        ASSERT_EQ(fdcc_controller_set_state(ctrl, in.q.data(), in.qd.data(), n), FDCC_OK) << fdcc_last_error();
        // A rest posture up to 0.1 rad away (within the margin these states keep).
        in.rest = in.q;
        if (c.p.nullspace_stiffness > 0) {
          for (double& r : in.rest) r += s.uniform(-0.1, 0.1);
          ASSERT_EQ(fdcc_controller_set_posture(ctrl, in.rest.data(), n), FDCC_OK) << fdcc_last_error();
        }
        ASSERT_EQ(fdcc_controller_set_target_pose(ctrl, &target), FDCC_OK);
        ASSERT_EQ(fdcc_controller_set_target_wrench(ctrl, &fd), FDCC_OK);
        std::vector<double> q_cmd(n), qd_cmd(n);
        ASSERT_EQ(fdcc_controller_update(ctrl, in.q.data(), n, &sensor, dt, q_cmd.data(), qd_cmd.data()), FDCC_OK)
            << fdcc_last_error();

        std::vector<double> q_ref, qd_ref;
        reference_step(l.chain, "sensor_link", c.p, dt, in, &q_ref, &qd_ref);
        const std::string ctx = state_text(r.name + "/" + c.name, in.q);
        compare("fdcc step q", q_cmd, q_ref, ctx);
        compare("fdcc step qd", qd_cmd, qd_ref, ctx);
        if (c.p.nullspace_stiffness > 0 && n > 6 && k % 4 != 3) {
          // A second step from there, with the curvature share the first
          // one carried (the stabilizer off: it may act from the second
          // update on, and is not what this checks).
          ASSERT_EQ(fdcc_controller_set_param(ctrl, "stabilizer/enabled", 0.0), FDCC_OK);
          StepInput next = in;
          next.q = q_ref;
          next.qd = qd_ref;
          std::vector<double> carried;
          std::vector<double> q1, qd1;
          reference_step(l.chain, "sensor_link", c.p, dt, in, &q1, &qd1, &carried);
          next.carried = carried;
          std::vector<double> q_cmd2(n), qd_cmd2(n);
          ASSERT_EQ(fdcc_controller_update(ctrl, q_cmd.data(), n, &sensor, dt, q_cmd2.data(), qd_cmd2.data()), FDCC_OK)
              << fdcc_last_error();
          std::vector<double> q_ref2, qd_ref2;
          reference_step(l.chain, "sensor_link", c.p, dt, next, &q_ref2, &qd_ref2);
          compare("fdcc 2nd step q", q_cmd2, q_ref2, ctx);
          compare("fdcc 2nd step qd", qd_cmd2, qd_ref2, ctx);
          ASSERT_EQ(fdcc_controller_set_param(ctrl, "stabilizer/enabled", 1.0), FDCC_OK);
        }
      }
      fdcc_controller_free(ctrl);
    }
  }
}

// Prints the worst error per quantity over everything above; silences
// kdl_parser's notes on root links with inertia (KDL ignores those, as we do).
class Report : public ::testing::Environment {
 public:
  void SetUp() override { console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR); }
  void TearDown() override {
    std::printf("KDL oracle: worst relative error per quantity\n");
    for (const auto& [what, w] : report()) std::printf("  %-26s %.3e  (%s)\n", what.c_str(), w.error, w.where.c_str());
  }
};
const auto* const kReport = ::testing::AddGlobalTestEnvironment(new Report);

}  // namespace
