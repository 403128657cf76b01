// The options of every command that reads a user's clip: the rig (--map,
// --rest, --up, --scale) and the frame rate of an AMC (--input-fps).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "motiongen/mocap/motion_file.h"
#include "motiongen/retarget/rig_clip.h"

namespace motiongen::cli {

struct ClipArgs {
  std::string map, rest, up;
  double scale = 0;
  double input_fps = 0;
};

inline void add_clip_options(CLI::App* sub, ClipArgs* a) {
  sub->add_option("--map", a->map,
                  "skeleton map for a rig no built-in map fits: lines 'MODEL_BONE RIG_JOINT', # comments");
  sub->add_option("--rest", a->rest, "a BVH of the rig whose first frame is its rest pose (default: the OFFSET pose)");
  sub->add_option("--up", a->up, "the rig's up axis, y or z (default: detected from the rest pose)")
      ->check(CLI::IsMember({"y", "z"}));
  sub->add_option("--scale", a->scale, "rig lengths to model lengths (default: the ratio of the rest leg lengths)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--input-fps", a->input_fps,
                  "frame rate of an AMC (default: its '# fps' comment, else 120; a BVH has its own)")
      ->check(CLI::PositiveNumber);
}

inline retarget::RigOptions rig_options(const ClipArgs& a) {
  retarget::RigOptions o;
  o.map_file = a.map;
  o.rest_file = a.rest;
  if (!a.up.empty()) o.up_axis = a.up == "z" ? 2 : 1;
  if (a.scale > 0) o.scale = a.scale;
  return o;
}

inline void apply_input_fps(const ClipArgs& a, LoadOptions* o) {
  if (a.input_fps > 0) o->fps = a.input_fps;
}

}  // namespace motiongen::cli
