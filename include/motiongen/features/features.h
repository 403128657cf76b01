// Per-frame features of a clip for recognition and generation.
//
//  - euler: the paper's features, every rotational DOF of the AMC (59 for a
//    CMU/HDM05 skeleton), in degrees, each channel shifted by whole turns so
//    its median lies within +-180 (angles in this data drift by multiples of
//    360 per clip, which wrecks min-max ranges).
//  - expmap: a flip-free rotation feature: each bone's local rotation R
//    (composed from its DOF) as an exponential map (axis * angle, degrees),
//    kept continuous from frame to frame; 1-DOF bones keep their angle.
//    Euler flips of 60-179 degrees within a frame or two (near gimbal lock)
//    vanish in this representation.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "motiongen/mocap/clip.h"
#include "motiongen/mocap/fk.h"
#include "motiongen/mocap/math.h"

namespace motiongen::features {

enum class Kind { euler, expmap };
std::string kind_name(Kind k);
Kind kind_from_name(const std::string& s);  // throws Error

// Feature clip (channel names like "lfemur.rx", or "lfemur.e0".."e2").
Clip extract(const Clip& clip, Kind kind);

// Axis-angle vector (radians, angle in [0, pi]) of a rotation matrix: the
// expmap features' per-bone value before whole turns are unwrapped.
Vec3 rotation_log(const Mat3& r);

// Subtracts each channel's mean over the clip (in place): what is left is the
// motion about the performer's own mean pose.
void center_channels(Clip& clip);

// How fast the body travels, a cue the rotational DOF lack (tempo tells walk
// from slow walk only in part: CMU's slow walks go at 0.4-1.05 leg lengths
// per second, its walks at 1.2-1.7, its run/jogs at 2.8-3.7 and runs at
// 3.6-3.8; a forward jump's root rises and falls, a slow walk's barely).
// Two channels per frame, in leg lengths per second so that performers of
// different size compare: "root_motion.speed", the root's horizontal speed
// (X-Z plane; Y is up), and "root_motion.vy", its vertical velocity, each a
// central difference over +-kRootMotionHalfSpan seconds (one-sided at the
// ends). The leg length is the root's height above the lowest point of the
// rest pose (rest_leg_length, mocap/fk.h). Needs the root's three translation channels
// in the clip; throws Error naming what is missing.
constexpr double kRootMotionHalfSpan = 0.05;
Clip root_motion(const Clip& clip);

// Min-max normalisation to [0, 1] per channel, ranges from training data.
struct Normalizer {
  std::vector<float> min, max;
  void fit(const std::vector<const Clip*>& clips);
  void apply(Clip& clip) const;   // in place; constant channels map to 0.5
  void invert(Clip& clip) const;  // back to feature units
};

// The root's world rotation split into heading (about the vertical: Y is up
// in ASF/AMC and BVH), pitch and roll, G = R_y(heading) R_x(pitch) R_z(roll),
// degrees, free of the coupling of Euler root angles with heading: a CMU
// walker who turns round has his AMC root rx and rz jump from about 0 to about
// 180, while his pitch and roll stay small. Of the two Euler solutions the
// one nearest (near_heading, 0, 0) is taken, which for an upright body
// (|pitch| well below 90) is the one with |pitch| < 90. Needs a root with
// three rotational DOF.
class RootHeading {
 public:
  explicit RootHeading(const Skeleton& skeleton);  // throws Error
  // Heading, pitch and roll of one frame (`row`: the full channel layout, in
  // `unit`); the heading is taken by whole turns nearest `near_heading`.
  std::array<double, 3> split(const float* row, AngleUnit unit, double near_heading = 0) const;
  // Writes the root's rotation channels of `row` for this heading, pitch and
  // roll: of the two Euler solutions (and their whole-turn equivalents), the
  // one nearest the row's current values.
  void compose(const std::array<double, 3>& heading_pitch_roll, float* row, AngleUnit unit) const;

 private:
  Convention convention_;
  Mat3 c_, c_inv_;                // Acclaim root orientation C (identity for BVH)
  std::array<int, 3> channel_{};  // the root's rotation channels, in DOF order
  std::array<int, 3> axis_{};     // their axes
};

}  // namespace motiongen::features
