#include "motiongen/mocap/math.h"

namespace motiongen {
namespace {

double wrap_near(double angle, double near) { return angle + 360.0 * std::round((near - angle) / 360.0); }

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

}  // namespace

std::array<double, 3> euler_from_matrix(const Mat3& r, std::array<int, 3> axes, std::array<double, 3> near) {
  // For R = R_i(a) R_j(b) R_k(c) with (i,j,k) a permutation, the standard
  // closed form: sign = +1 for cyclic (i,j,k), -1 otherwise.
  const int i = axes[0], j = axes[1], k = axes[2];
  const double sign = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  // R[i][k] = sign * sin(b)
  double sb = sign * r.m[i][k];
  sb = std::fmax(-1.0, std::fmin(1.0, sb));
  double a, b, c;
  b = std::asin(sb);
  const double cb = std::cos(b);
  if (cb > 1e-9) {
    a = std::atan2(-sign * r.m[j][k], r.m[k][k]);
    c = std::atan2(-sign * r.m[i][j], r.m[i][i]);
  } else {
    // Gimbal lock: only a +- c is determined; keep c from `near`.
    c = deg2rad(near[2]);
    // With b = +-90 deg, R_i(a) R_j(b) R_k(c): solve a from the remaining block.
    const Mat3 rk_inv = axis_rotation(k, -c);
    const Mat3 rb_inv = axis_rotation(j, -b);
    const Mat3 ra = r * rk_inv * rb_inv;
    a = std::atan2(ra.m[(i + 2) % 3][(i + 1) % 3], ra.m[(i + 1) % 3][(i + 1) % 3]);
  }
  std::array<double, 3> s1{rad2deg(a), rad2deg(b), rad2deg(c)};
  std::array<double, 3> s2{rad2deg(a) + 180.0, 180.0 - rad2deg(b), rad2deg(c) + 180.0};
  for (int n = 0; n < 3; ++n) {
    s1[n] = wrap_near(s1[n], near[n]);
    s2[n] = wrap_near(s2[n], near[n]);
  }
  return distance(s1, near) <= distance(s2, near) ? s1 : s2;
}

}  // namespace motiongen
