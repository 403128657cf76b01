// Adds the clip options (cli/clip_args.h) to a command.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "cli/clip_args.h"

namespace motiongen::cli {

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

}  // namespace motiongen::cli
