// What a Retargeter holds (built once by its constructor, read by to_model
// and to_rig) and the small vector helpers both use. Internal.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "motiongen/retarget/retarget.h"
#include "retarget/kinematics.h"

namespace motiongen::retarget {

inline Vec3 normalized(Vec3 v) { return (1.0 / norm(v)) * v; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline Vec3 unit_axis(int axis, double sign) {
  Vec3 v;
  v[axis] = sign;
  return v;
}

struct Retargeter::Impl {
  std::shared_ptr<const Skeleton> model, rig;
  RigMap map;
  detail::SkeletonKin mk, rk;
  std::vector<int> joint_of;     // per model bone: rig joint, -1 unmapped
  std::vector<int> carrier_of;   // per rig joint: the deepest model bone it carries, -1 none
  std::vector<Mat3> m_to_model;  // per model bone: W0^-1 A^-1 Q  (G = A W M)
  std::vector<Mat3> k_to_rig;    // per rig joint: Q^-1 A W0     (W = A^-1 G K)
  Mat3 a, a_inv;
  // Twist fix-up for a 3-DOF bone whose next mapped bone is a hinge (one
  // rotation DOF: knees, elbows): the bone's twist about its own axis is the
  // one, nearest the rig's, that lets the hinge reach the rig's direction.
  struct Hinge {
    int child = -1;
    Vec3 axis;     // the hinge axis in the bone's frame (C_child e_axis)
    double k = 0;  // axis . child rest direction (kept by any hinge angle)
  };
  std::vector<Hinge> hinge;
  std::vector<Vec3> dir;        // per model bone: its rest direction used for Q (unit; zero when none)
  std::vector<int> root_chain;  // rig joints from the rig's root down to the model root's joint
  std::vector<float> rest_frame;
  int up = 1;
  double scale = 1, rig_leg = 0;
  std::vector<std::string> unmapped, ignored, notes;
};

}  // namespace motiongen::retarget
