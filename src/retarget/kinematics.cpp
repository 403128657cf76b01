#include "retarget/kinematics.h"

#include <algorithm>
#include <cmath>

namespace motiongen::retarget::detail {

SkeletonKin describe(const Skeleton& sk) {
  SkeletonKin out;
  out.acclaim = sk.convention() == Convention::acclaim;
  out.angle_scale = out.acclaim && sk.units().angle == AngleUnit::radians ? deg2rad(1.0) : 1.0;
  out.bones.resize(static_cast<std::size_t>(sk.bone_count()));
  for (int b = 0; b < sk.bone_count(); ++b) {
    const Bone& bone = sk.bone(b);
    BoneKin& k = out.bones[static_cast<std::size_t>(b)];
    k.parent = bone.parent;
    k.depth = bone.parent < 0 ? 0 : out.bones[static_cast<std::size_t>(bone.parent)].depth + 1;
    k.has_axis = out.acclaim;
    k.c = out.acclaim ? bone.axis_matrix : Mat3::identity();
    k.c_inv = out.acclaim ? bone.axis_matrix_inv : Mat3::identity();
    // Acclaim `dof rx ry rz` is R = Rz Ry Rx (the first listed applied first);
    // BVH `Zrotation Yrotation Xrotation` is R = Rz Ry Rx (the first listed leftmost).
    std::vector<std::pair<int, int>> rot;  // (axis, channel)
    for (std::size_t d = 0; d < bone.dofs.size(); ++d) {
      const int ch = bone.first_channel + static_cast<int>(d);
      if (is_rotation(bone.dofs[d]))
        rot.emplace_back(dof_axis(bone.dofs[d]), ch);
      else if (is_translation(bone.dofs[d]))
        k.tchan[static_cast<std::size_t>(dof_axis(bone.dofs[d]))] = ch;
    }
    if (out.acclaim) std::reverse(rot.begin(), rot.end());
    k.rotations = static_cast<int>(rot.size());
    std::vector<std::pair<int, int>> order = rot;
    for (int a = 0; a < 3; ++a)
      if (std::none_of(rot.begin(), rot.end(), [a](const std::pair<int, int>& p) { return p.first == a; }))
        order.emplace_back(a, -1);
    for (std::size_t i = 0; i < 3; ++i) {
      k.axes[i] = order[i].first;
      k.chan[i] = order[i].second;
    }
  }
  return out;
}

Mat3 compose_local(const BoneKin& k, const float* row, double to_rad) {
  Mat3 r = Mat3::identity();
  // r = R_a0 R_a1 R_a2: apply the rightmost first (rotate_about_axis multiplies on the left).
  for (int i = 2; i >= 0; --i) {
    const int ch = k.chan[static_cast<std::size_t>(i)];
    if (ch >= 0) rotate_about_axis(r, k.axes[static_cast<std::size_t>(i)], row[ch] * to_rad);
  }
  return r;
}

Mat3 world_of(const BoneKin& k, const Mat3& parent_world, const Mat3& local) {
  return k.has_axis ? parent_world * k.c * local * k.c_inv : parent_world * local;
}

Mat3 local_for(const BoneKin& k, const Mat3& parent_world, const Mat3& target) {
  const Mat3 rel = parent_world.transposed() * target;
  return k.has_axis ? k.c_inv * rel * k.c : rel;
}

Mat3 decompose_into(const BoneKin& k, const Mat3& local, std::array<double, 3>& prev, double unit, float* row) {
  if (k.rotations == 0) return Mat3::identity();
  prev = euler_from_matrix(local, k.axes, prev);
  for (std::size_t i = 0; i < 3; ++i)
    if (k.chan[i] >= 0) row[k.chan[i]] = static_cast<float>(prev[i] * unit);
  if (k.rotations == 3) return local;
  Mat3 r = Mat3::identity();
  for (int i = 2; i >= 0; --i)
    if (k.chan[static_cast<std::size_t>(i)] >= 0)
      rotate_about_axis(r, k.axes[static_cast<std::size_t>(i)], deg2rad(prev[static_cast<std::size_t>(i)]));
  return r;
}

Mat3 rotation_between(Vec3 a, Vec3 b) {
  const Vec3 v{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  const double c = dot(a, b);
  Mat3 r = Mat3::identity();
  if (c < -1 + 1e-12) {  // opposite: half a turn about an axis perpendicular to a
    Vec3 p = std::abs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    p = p - dot(p, a) * a;
    p = (1.0 / norm(p)) * p;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = 2 * p[i] * p[j] - (i == j ? 1.0 : 0.0);
    return r;
  }
  // Rodrigues: R = I + [v]x + [v]x^2 / (1 + c).
  const double k[3][3] = {{0, -v.z, v.y}, {v.z, 0, -v.x}, {-v.y, v.x, 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double k2 = 0;
      for (int m = 0; m < 3; ++m) k2 += k[i][m] * k[m][j];
      r.m[i][j] += k[i][j] + k2 / (1 + c);
    }
  return r;
}

}  // namespace motiongen::retarget::detail
