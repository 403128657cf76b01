// Foot skating: how fast a foot slides while it is on the ground, a measure
// of generated motion beside the same measure on real clips.
//
// Points: the ends of the ASF's lfoot and ltoes bones (the ball and the tip
// of the left foot), and rfoot and rtoes. The ground at a frame is the lowest
// of those points within `ground_window_seconds` either side (so that a slope
// or a drifting floor height is followed). Skating: the horizontal speed of
// each point between consecutive frames, weighted by how close to the ground
// it is (2 - 2^(h / H), h its mean height above the ground over the two
// frames, H = `contact_height` rest leg lengths: weight 1 on the ground, 0
// at H and above; the weighting of Zhang et al., "Mode-adaptive neural
// networks for quadruped motion control", 2018), averaged over the weights,
// in rest leg lengths per second.
#pragma once

#include "motiongen/mocap/clip.h"

namespace motiongen {

struct FootSkatingSettings {
  double contact_height = 0.03;        // H, rest leg lengths above the ground (about 2.5 cm)
  double ground_window_seconds = 1.0;  // either side
  void validate() const;               // throws Error
};

struct FootSkating {
  bool found = false;        // an Acclaim clip with lfoot and rfoot, 2 frames or more, and contact somewhere
  double speed = 0;          // leg lengths per second, the weighted mean over contact frame pairs
  double contact_share = 0;  // of the point-frames, those within H of the ground
  int contact_pairs = 0;     // consecutive frame pairs with a positive weight, summed over the points
  double travel = 0;         // the root's mean horizontal speed, leg lengths per second (for scale)
};

FootSkating foot_skating(const Clip& clip, const FootSkatingSettings& settings = {});

}  // namespace motiongen
