// The options of every command that reads a user's clip, as plain data (the
// torch module gets them as JSON): the rig (--map, --rest, --up, --scale)
// and the frame rate of an AMC (--input-fps). cli/rig_args.h adds them to a
// command.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "motiongen/mocap/motion_file.h"
#include "motiongen/retarget/rig_clip.h"

namespace motiongen::cli {

struct ClipArgs {
  std::string map, rest, up;
  double scale = 0;
  double input_fps = 0;
};

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ClipArgs, map, rest, up, scale, input_fps)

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
