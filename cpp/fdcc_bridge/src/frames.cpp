#include "fdcc_bridge/frames.h"

#include <cmath>

namespace fdcc_bridge {

namespace {

using V3 = std::array<double, 3>;

V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }

V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

}  // namespace

Rigid Rigid::of(const fdcc_pose& pose) noexcept {
  const double* o = pose.orientation;
  const double n = std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2] + o[3] * o[3]);
  const double x = o[0] / n, y = o[1] / n, z = o[2] / n, w = o[3] / n;
  Rigid t;
  t.r = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
         2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
         2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
  t.t = {pose.position[0], pose.position[1], pose.position[2]};
  return t;
}

fdcc_pose Rigid::pose() const noexcept {
  // The largest of w, x, y, z first (and positive): no division by a small
  // number.
  const auto& m = r;
  double x, y, z, w;
  const double trace = m[0] + m[4] + m[8];
  if (trace > 0.0) {
    const double s = 2.0 * std::sqrt(1.0 + trace);
    w = 0.25 * s;
    x = (m[7] - m[5]) / s;
    y = (m[2] - m[6]) / s;
    z = (m[3] - m[1]) / s;
  } else if (m[0] > m[4] && m[0] > m[8]) {
    const double s = 2.0 * std::sqrt(1.0 + m[0] - m[4] - m[8]);
    w = (m[7] - m[5]) / s;
    x = 0.25 * s;
    y = (m[1] + m[3]) / s;
    z = (m[2] + m[6]) / s;
  } else if (m[4] > m[8]) {
    const double s = 2.0 * std::sqrt(1.0 + m[4] - m[0] - m[8]);
    w = (m[2] - m[6]) / s;
    x = (m[1] + m[3]) / s;
    y = 0.25 * s;
    z = (m[5] + m[7]) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m[8] - m[0] - m[4]);
    w = (m[3] - m[1]) / s;
    x = (m[2] + m[6]) / s;
    y = (m[5] + m[7]) / s;
    z = 0.25 * s;
  }
  const double n = 1.0 / std::sqrt(x * x + y * y + z * z + w * w);
  return fdcc_pose{{t[0], t[1], t[2]}, {x * n, y * n, z * n, w * n}};
}

Rigid Rigid::operator*(const Rigid& o) const noexcept {
  Rigid c;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      c.r[3 * i + j] = r[3 * i] * o.r[j] + r[3 * i + 1] * o.r[3 + j] + r[3 * i + 2] * o.r[6 + j];
    }
  }
  c.t = add(rotate(o.t), t);
  return c;
}

Rigid Rigid::inverse() const noexcept {
  Rigid inv;
  inv.r = {r[0], r[3], r[6], r[1], r[4], r[7], r[2], r[5], r[8]};
  const V3 back = rotate_back(t);
  inv.t = {-back[0], -back[1], -back[2]};
  return inv;
}

V3 Rigid::rotate(const V3& v) const noexcept {
  return {r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
          r[6] * v[0] + r[7] * v[1] + r[8] * v[2]};
}

V3 Rigid::rotate_back(const V3& v) const noexcept {
  return {r[0] * v[0] + r[3] * v[1] + r[6] * v[2], r[1] * v[0] + r[4] * v[1] + r[7] * v[2],
          r[2] * v[0] + r[5] * v[1] + r[8] * v[2]};
}

fdcc_pose Frames::compliance_target(const Rigid& base_from_frame, const fdcc_pose& ee_target) const noexcept {
  return (base_from_frame * Rigid::of(ee_target) * ee_to_compliance_).pose();
}

EndEffector Frames::end_effector(const fdcc_pose& compliance, const double twist[6]) const noexcept {
  const Rigid c = Rigid::of(compliance);
  const Rigid ee = c * ee_to_compliance_.inverse();
  const V3 w{twist[3], twist[4], twist[5]};
  const V3 v = add(V3{twist[0], twist[1], twist[2]}, cross(w, sub(ee.t, c.t)));
  return EndEffector{ee.pose(), {v[0], v[1], v[2], w[0], w[1], w[2]}};
}

std::array<double, 6> Frames::in_link(const fdcc_pose& compliance, const double wrench[6]) const noexcept {
  // The state's wrenches act at the compliance point, in base axes; the
  // link's origin is the compliance point unless tcp_offset moves it.
  const Rigid c = Rigid::of(compliance);
  const Rigid link = c * tcp_offset_.inverse();
  const V3 f{wrench[0], wrench[1], wrench[2]};
  const V3 tau = add(V3{wrench[3], wrench[4], wrench[5]}, cross(sub(c.t, link.t), f));
  const V3 fl = link.rotate_back(f), tl = link.rotate_back(tau);
  return {fl[0], fl[1], fl[2], tl[0], tl[1], tl[2]};
}

}  // namespace fdcc_bridge
