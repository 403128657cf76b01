// Gait of a clip, for telling whether its frame rate is plausible: how many
// strides per second the legs swing and whether both feet ever leave the
// ground (a run) or never do (a walk).
#pragma once

#include <string>

#include "motiongen/mocap/clip.h"

namespace motiongen {

struct Gait {
  bool found = false;       // the clip has the ASF's legs and walks or runs
  double stride_hz = 0;     // strides (two steps) per second at the clip's rate
  double flight_share = 0;  // share of frames with both feet off the ground
  double periodicity = 0;   // autocorrelation at the stride period (0..1)
};

// The stride frequency is the dominant period (0.2 .. 4 s) of lfemur.rx -
// rfemur.rx by autocorrelation; a foot is on the ground while its lowest
// point (foot or toes) is within 10 % of the rest leg length of the lowest
// foot within a stride either side. Locomotion only (found = false
// otherwise): the thighs' difference varies by 8 degrees (standard
// deviation) or more and the root travels half a rest leg length or more per
// stride. Needs an Acclaim clip with lfemur, rfemur, lfoot and rfoot.
Gait estimate_gait(const Clip& clip);

// A one-line warning when the motion looks too fast for the clip's frame
// rate (a 60-fps recording read at 120 fps): a walk (no flight phase) above
// 1.6 strides per second (192 steps a minute, faster than race walking), or
// any gait above 2.4 strides per second (288 steps a minute, a sprinter's
// top cadence); "" otherwise.
std::string frame_rate_warning(const Clip& clip);

}  // namespace motiongen
