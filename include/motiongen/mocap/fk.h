// Forward kinematics: world positions of a skeleton's points for every frame
// of a clip with the skeleton's full channel layout.
//
// Acclaim (ASF/AMC, CMU convention): one point per bone, at the bone's end;
// point 0 is the root position. G_b = G_parent * C_b * R_b * C_b^-1 and
// end_b = end_parent + G_b * (direction_b * length_b).
// BVH: one point per joint (at the joint) followed by one per End Site;
// W_j = W_parent * R_j and p_j = p_parent + W_parent * o_j, where o_j is the
// OFFSET with each axis that has a position channel replaced by its value.
// Positions are in the skeleton's length unit.
#pragma once

#include <string>
#include <vector>

#include "motiongen/mocap/clip.h"

namespace motiongen {

struct JointPositions {
  std::vector<std::string> names;  // Acclaim: bone names; BVH: joints, then "<joint>.end"
  std::vector<int> parents;        // parent point, -1 for the root
  std::vector<int> bone_of_point;  // skeleton bone index of each point
  int frames = 0;
  int points = 0;
  std::vector<Vec3> xyz;  // frames * points
  const Vec3& at(int frame, int point) const {
    return xyz[static_cast<std::size_t>(frame) * static_cast<std::size_t>(points) + static_cast<std::size_t>(point)];
  }
};

JointPositions forward_kinematics(const Clip& clip);

// The same pass, also writing each frame's bone rotations (frames * bones,
// frame-major) where the pointers are not null: `local` the rotation relative
// to the parent (Acclaim C * R * C^-1, BVH R), `world` the bone's world
// rotation. See rotations.h for the forms.
JointPositions forward_kinematics(const Clip& clip, std::vector<Mat3>* local, std::vector<Mat3>* world);

// The root's height above the lowest point of the skeleton's rest pose (all
// channels zero: Acclaim's bone directions, BVH's OFFSETs and End Sites), in
// the skeleton's length unit: a leg length for scaling root motion between
// skeletons and units. Throws Error when no point lies below the root.
double rest_leg_length(const Skeleton& skeleton);

}  // namespace motiongen
