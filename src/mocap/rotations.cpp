#include "motiongen/mocap/rotations.h"

#include <algorithm>
#include <cmath>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

namespace motiongen {

RotationSpace rotation_space_from_name(std::string_view name) {
  if (name == "local") return RotationSpace::local;
  if (name == "world") return RotationSpace::world;
  throw Error("rotation space must be local or world, not '" + std::string(name) + "'");
}

RotationForm rotation_form_from_name(std::string_view name) {
  if (name == "matrix") return RotationForm::matrix;
  if (name == "quat") return RotationForm::quat;
  if (name == "expmap") return RotationForm::expmap;
  if (name == "6d") return RotationForm::sixd;
  throw Error("rotation form must be quat, matrix, expmap or 6d, not '" + std::string(name) + "'");
}

std::string_view rotation_form_name(RotationForm form) {
  switch (form) {
    case RotationForm::matrix:
      return "matrix";
    case RotationForm::quat:
      return "quat";
    case RotationForm::expmap:
      return "expmap";
    case RotationForm::sixd:
      return "6d";
  }
  return "";
}

int rotation_form_size(RotationForm form) {
  switch (form) {
    case RotationForm::matrix:
      return 9;
    case RotationForm::quat:
      return 4;
    case RotationForm::expmap:
      return 3;
    case RotationForm::sixd:
      return 6;
  }
  return 0;
}

std::vector<Mat3> joint_rotations(const Clip& clip, RotationSpace space) {
  std::vector<Mat3> out;
  forward_kinematics(clip, space == RotationSpace::local ? &out : nullptr,
                     space == RotationSpace::world ? &out : nullptr);
  return out;
}

std::vector<float> joint_rotations(const Clip& clip, RotationSpace space, RotationForm form) {
  const std::vector<Mat3> rotations = joint_rotations(clip, space);
  const std::size_t k = static_cast<std::size_t>(rotation_form_size(form));
  std::vector<float> out(rotations.size() * k);
  double v[9];
  for (std::size_t i = 0; i < rotations.size(); ++i) {
    rotation_values(rotations[i], form, v);
    for (std::size_t j = 0; j < k; ++j) out[i * k + j] = static_cast<float>(v[j]);
  }
  return out;
}

void rotation_values(const Mat3& r, RotationForm form, double* out) {
  switch (form) {
    case RotationForm::matrix:
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) *out++ = r.m[i][j];
      break;
    case RotationForm::quat:
      for (double v : quat_from_matrix(r)) *out++ = v;
      break;
    case RotationForm::expmap:
      for (double v : expmap_from_matrix(r)) *out++ = v;
      break;
    case RotationForm::sixd:
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i) *out++ = r.m[i][j];
      break;
  }
}

std::array<double, 4> quat_from_matrix(const Mat3& r) {
  // Shepperd's method: the largest of w, x, y, z from the diagonal, the rest
  // from the off-diagonal sums and differences (stable for every rotation).
  const auto& m = r.m;
  const double trace = m[0][0] + m[1][1] + m[2][2];
  std::array<double, 4> q{};
  if (trace >= m[0][0] && trace >= m[1][1] && trace >= m[2][2]) {
    const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 + trace));
    q = {0.25 * s, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s};
  } else if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) {
    const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 + m[0][0] - m[1][1] - m[2][2]));
    q = {(m[2][1] - m[1][2]) / s, 0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s};
  } else if (m[1][1] >= m[2][2]) {
    const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 - m[0][0] + m[1][1] - m[2][2]));
    q = {(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s};
  } else {
    const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 - m[0][0] - m[1][1] + m[2][2]));
    q = {(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s};
  }
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double sign = q[0] < 0 ? -1.0 : 1.0;
  for (double& v : q) v *= sign / n;
  return q;
}

Mat3 matrix_from_quat(const std::array<double, 4>& quat) {
  const double n = std::sqrt(quat[0] * quat[0] + quat[1] * quat[1] + quat[2] * quat[2] + quat[3] * quat[3]);
  const double w = quat[0] / n, x = quat[1] / n, y = quat[2] / n, z = quat[3] / n;
  Mat3 r;
  r.m = {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
  return r;
}

std::array<double, 3> expmap_from_matrix(const Mat3& r) {
  // Through the quaternion: angle = 2 atan2(|v|, w) with w >= 0 is in [0, pi]
  // and stays accurate near 0 and near pi, where the matrix formulas do not.
  const std::array<double, 4> q = quat_from_matrix(r);
  const double s = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (s < 1e-12) return {2 * q[1], 2 * q[2], 2 * q[3]};  // angle ~ 2 s: the first-order term
  const double angle = 2.0 * std::atan2(s, q[0]);
  return {q[1] / s * angle, q[2] / s * angle, q[3] / s * angle};
}

Mat3 matrix_from_expmap(const std::array<double, 3>& v) {
  const double angle = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (angle < 1e-12) return matrix_from_quat({1, v[0] / 2, v[1] / 2, v[2] / 2});
  const double half = angle / 2, s = std::sin(half) / angle;
  return matrix_from_quat({std::cos(half), v[0] * s, v[1] * s, v[2] * s});
}

}  // namespace motiongen
