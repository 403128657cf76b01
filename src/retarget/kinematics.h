// The rotation side of a skeleton, for retargeting: each bone's channels as
// a composition order, its axis frame (Acclaim's C; identity for BVH), and
// the composition / decomposition of local rotations against world ones.
#pragma once

#include <array>
#include <vector>

#include "motiongen/mocap/skeleton.h"

namespace motiongen::retarget::detail {

struct BoneKin {
  int parent = -1;
  bool has_axis = false;                 // Acclaim: C != identity is applied
  Mat3 c, c_inv;                         // Acclaim C, C^-1 (identity for BVH)
  std::array<int, 3> axes{};             // composition order, leftmost factor first
  std::array<int, 3> chan{};             // channel of axes[k] (-1: the bone lacks that rotation)
  int rotations = 0;                     // rotation DOF
  std::array<int, 3> tchan{-1, -1, -1};  // translation channel per axis x, y, z (-1: none)
  int depth = 0;
};

struct SkeletonKin {
  bool acclaim = false;
  std::vector<BoneKin> bones;
  double angle_scale = 1;  // the skeleton's angle unit per degree (1, or pi/180 for radians)
};

SkeletonKin describe(const Skeleton& skeleton);

// Local rotation of bone `k` from channel values (`to_rad` per channel unit).
Mat3 compose_local(const BoneKin& k, const float* row, double to_rad);
// The world rotation of a bone: G_parent * C * L * C^-1 (Acclaim) or G_parent * L.
Mat3 world_of(const BoneKin& k, const Mat3& parent_world, const Mat3& local);
// The local rotation that gives world rotation `target` under `parent_world`.
Mat3 local_for(const BoneKin& k, const Mat3& parent_world, const Mat3& target);

// Writes the angles (degrees times `unit`) of `local` decomposed in k's
// order into `row` (continuing `prev`, updated) and returns the local
// rotation the written DOF give (== local when the bone has all three).
Mat3 decompose_into(const BoneKin& k, const Mat3& local, std::array<double, 3>& prev, double unit, float* row);

// Smallest rotation taking unit vector a onto unit vector b.
Mat3 rotation_between(Vec3 a, Vec3 b);

}  // namespace motiongen::retarget::detail
