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

#include <string>
#include <vector>

#include "mocap/clip.h"

namespace motiongen::features {

enum class Kind { euler, expmap };
std::string kind_name(Kind k);
Kind kind_from_name(const std::string& s);  // throws Error

// Feature clip (channel names like "lfemur.rx", or "lfemur.e0".."e2").
Clip extract(const Clip& clip, Kind kind);

// Subtracts each channel's mean over the clip (in place): what is left is the
// motion about the performer's own mean pose.
void center_channels(Clip& clip);

// Min-max normalisation to [0, 1] per channel, ranges from training data.
struct Normalizer {
  std::vector<float> min, max;
  void fit(const std::vector<const Clip*>& clips);
  void apply(Clip& clip) const;    // in place; constant channels map to 0.5
  void invert(Clip& clip) const;   // back to feature units
};

}  // namespace motiongen::features
