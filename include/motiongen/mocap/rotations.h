// Joint rotations of a clip, per frame and bone, and the rotation forms
// learning code uses.
//
// local: each bone's rotation relative to its parent in the rest pose. For an
//   Acclaim skeleton that is C * R * C^-1 (R composed from the bone's DOF, C
//   its `axis`; the root's `orientation` likewise); for BVH the joint's R.
//   Bones without rotational DOF have the identity.
// world: the bone's rotation in the world frame (G_b of forward kinematics,
//   the product of the local rotations from the root down).
// Forms (per rotation, in this order):
//   matrix  3 x 3, row-major, acting on column vectors;
//   quat    w x y z, unit, w >= 0;
//   expmap  axis * angle (radians), angle in [0, pi];
//   6d      the matrix's first two columns (r00 r10 r20 r01 r11 r21), as in
//           Zhou et al. 2019, "On the continuity of rotation representations".
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "motiongen/mocap/clip.h"

namespace motiongen {

enum class RotationSpace { local, world };
enum class RotationForm { matrix, quat, expmap, sixd };

RotationSpace rotation_space_from_name(std::string_view name);  // "local" | "world"; throws Error
RotationForm rotation_form_from_name(std::string_view name);    // "matrix" | "quat" | "expmap" | "6d"
std::string_view rotation_form_name(RotationForm form);
int rotation_form_size(RotationForm form);  // 9, 4, 3, 6

// frames * bones rotations (frame-major); the clip needs its skeleton's full
// channel layout (throws Error otherwise).
std::vector<Mat3> joint_rotations(const Clip& clip, RotationSpace space);

// frames * bones * rotation_form_size(form) values.
std::vector<float> joint_rotations(const Clip& clip, RotationSpace space, RotationForm form);

// The rotation_form_size(form) values of one rotation in that form, to `out`.
void rotation_values(const Mat3& r, RotationForm form, double* out);

std::array<double, 4> quat_from_matrix(const Mat3& r);  // w x y z, w >= 0
Mat3 matrix_from_quat(const std::array<double, 4>& q);  // q need not be unit
std::array<double, 3> expmap_from_matrix(const Mat3& r);
Mat3 matrix_from_expmap(const std::array<double, 3>& v);

}  // namespace motiongen
