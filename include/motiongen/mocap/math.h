// Small fixed-size linear algebra for kinematics: 3-vectors and 3x3 rotation
// matrices acting on column vectors (p' = M * p), all in double precision.
#pragma once

#include <array>
#include <cmath>

namespace motiongen {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }

struct Mat3 {
  // m[row][col]
  std::array<std::array<double, 3>, 3> m{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  static Mat3 identity() { return Mat3{}; }
  Mat3 transposed() const {
    Mat3 t;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) t.m[r][c] = m[c][r];
    return t;
  }
};

inline Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
  return r;
}

inline Vec3 operator*(const Mat3& a, Vec3 v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z, a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}

constexpr double kPi = 3.14159265358979323846;
inline double deg2rad(double d) { return d * (kPi / 180.0); }
inline double rad2deg(double r) { return r * (180.0 / kPi); }
// An angle difference in degrees wrapped to [-180, 180].
inline double wrap180(double degrees) { return std::remainder(degrees, 360.0); }

// Rotation by `radians` about coordinate axis 0 (x), 1 (y) or 2 (z).
inline Mat3 axis_rotation(int axis, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  Mat3 r;
  if (axis == 0) {
    r.m = {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  } else if (axis == 1) {
    r.m = {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  } else {
    r.m = {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  }
  return r;
}

// r = axis_rotation(axis, radians) * r, in place (the rows the rotation
// mixes, with one sincos): what composing Euler angles one axis at a time needs.
inline void rotate_about_axis(Mat3& r, int axis, double radians) {
  double s, c;
  ::sincos(radians, &s, &c);
  const int a = axis == 0 ? 1 : axis == 1 ? 2 : 0;  // the two rows the rotation mixes
  const int b = axis == 0 ? 2 : axis == 1 ? 0 : 1;  // (row a' = c a - s b, b' = s a + c b)
  for (int j = 0; j < 3; ++j) {
    const double ra = r.m[a][j], rb = r.m[b][j];
    r.m[a][j] = c * ra - s * rb;
    r.m[b][j] = s * ra + c * rb;
  }
}

// Euler angles (degrees) of R = R_{a0}(e0) * R_{a1}(e1) * R_{a2}(e2), i.e. the
// first axis is the outermost (leftmost) factor, as in BVH channel lists.
// Axes must be a permutation of {0,1,2}. Of the two solutions, returns the one
// closest to `near` (after adding multiples of 360 to each angle), so a
// sequence of frames decomposes without jumps.
std::array<double, 3> euler_from_matrix(const Mat3& r, std::array<int, 3> axes, std::array<double, 3> near);

}  // namespace motiongen
