// Reads a two-joint BVH, runs forward kinematics and DTW, and validates the
// discriminator's default settings: headers and libraries from the installed
// prefix only. Exit 0 and one line on success.
#include <cmath>
#include <cstdio>

#include "motiongen/discriminator/discriminator.h"
#include "motiongen/dtw/dtw.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

int main() {
  const char* text =
      "HIERARCHY\nROOT hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
      "Yrotation\n"
      " JOINT knee\n {\n  OFFSET 0 -2 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 -2 "
      "0\n  }\n }\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.5\n0 4 0 0 0 0 0 0 0\n0 4 0 0 0 0 90 0 0\n";
  try {
    const motiongen::Clip clip = motiongen::parse_bvh(text);
    const motiongen::JointPositions pos = motiongen::forward_kinematics(clip);
    // Frame 1: the knee bent 90 degrees about z swings the foot to x = +-2 at the knee's height.
    const motiongen::Vec3& foot = pos.at(1, pos.points - 1);
    if (clip.frames() != 2 || std::fabs(std::fabs(foot.x) - 2.0) > 1e-6 || std::fabs(foot.y - 2.0) > 1e-6) {
      std::fprintf(stderr, "consumer: unexpected foot position %g %g %g\n", foot.x, foot.y, foot.z);
      return 1;
    }
    motiongen::dtw::Workspace ws;
    const float d = motiongen::dtw::distance({0, 1, 2, 3}, {0, 1, 1, 2, 3}, motiongen::dtw::Band{}, ws);
    if (d != 0.0f) {
      std::fprintf(stderr, "consumer: DTW of a sequence and its slowed copy is %g, not 0\n", d);
      return 1;
    }
    motiongen::discriminator::Settings settings;
    settings.validate();
    std::printf("consumer: %d frames, %d points, foot at (%g, %g), dtw %g\n", clip.frames(), pos.points, foot.x, foot.y,
                d);
  } catch (const motiongen::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
