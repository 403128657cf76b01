// Conversion between the Acclaim (ASF/AMC) and BVH conventions, exact up to
// float rounding: forward kinematics of the result gives the same world
// positions as the input.
//
// Acclaim -> BVH: one BVH joint per ASF bone, placed at the bone's start (its
// parent's end); leaf bones get an End Site at their end. Each joint's
// rotation is C * R * C^-1 written as `Zrotation Yrotation Xrotation` (the
// order of a CMU `dof rx ry rz`), decomposed frame by frame without jumps;
// bones without DOF get no channels. The root keeps its translation.
//
// BVH -> Acclaim: one ASF bone per segment from a joint to its children (children
// at the same offset share one segment), carrying the joint's rotation with
// axis 0 0 0 and the DOF order that reproduces the BVH channel order. A joint
// with one segment names it (so a converted CMU clip keeps its bone names).
#pragma once

#include <string>

#include "motiongen/mocap/clip.h"

namespace motiongen {

Clip acclaim_to_bvh(const Clip& clip);
Clip bvh_to_acclaim(const Clip& clip);

// A BVH clip onto a given ASF skeleton by joint name (the inverse of
// acclaim_to_bvh, e.g. a CMU clip converted to BVH, read back as the CMU
// ASF's 62 AMC channels): each bone's rotation is C^-1 * M * C of the BVH
// joint of the same name, decomposed in the bone's DOF order frame by frame
// without jumps. Root translations are scaled by the ratio of the two
// skeletons' rest leg lengths (rest_leg_length), so a BVH in other units
// (centimetres) or of a taller performer moves as far, in the ASF's body
// size, as it does in its own (a ratio within 1e-4 of 1, as for a BVH
// written from this ASF, is taken as 1). When a leg length cannot be had
// (nothing below the root in a rest pose, e.g. a Z-up BVH) or the ratio is
// beyond 1/20..20, the translation stays in the BVH's units and `mapping`
// says why. Throws Error naming a bone with DOF that has no joint.
struct BvhMapping {
  double length_scale = 1;  // applied to the BVH's root translation
  std::string note;         // non-empty when the translation could not be scaled
};
Clip bvh_onto_acclaim(const Clip& bvh, std::shared_ptr<const Skeleton> asf, BvhMapping* mapping = nullptr);

// The motion mirrored left for right (across the vertical plane x = 0): each
// bone takes the values of its partner ("lfemur" <-> "rfemur", "l"/"r"
// prefixes; other bones their own), rx kept, ry and rz negated (M R M with
// M = diag(-1, 1, 1)), and tx negated. Needs an Acclaim skeleton whose
// partners have the same DOF and mirror-image axes (C_r = M C_l M, as in CMU
// and HDM05 ASFs) and a root position with x = 0 (checked; throws Error
// otherwise, or for a BVH skeleton); the rotations are then exactly mirrored,
// and so are the joint positions where the partners' bone directions are
// mirror images too (not checked: a measured skeleton is nearly symmetric).
Clip mirror_left_right(const Clip& clip);

}  // namespace motiongen
