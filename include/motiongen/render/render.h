// Pictures of clips without a browser or a display: the skeletons drawn as
// lines (orthographic, from the front, the side or above), several clips side
// by side, labelled; a filmstrip PNG or an animated GIF (libgd).
#pragma once

#include <string>
#include <vector>

#include "motiongen/mocap/clip.h"

namespace motiongen::render {

enum class View { front, side, top };          // looking along -z, along +x (from the right), down -y
View view_from_name(const std::string& name);  // "front" | "side" | "top"; throws Error

struct RenderSettings {
  // Frames drawn: first, last (inclusive; -1: the clip's last) and the step
  // between them. step 0: 8 frames evenly spread for a PNG, every frame
  // at 30 fps (step fps / 30) for a GIF.
  int first = 0, last = -1, step = 0;
  int cell = 240;  // pixels of one drawing, square
  View view = View::front;
  // Each drawing follows its clip's root horizontally (the body stays in the
  // cell as it walks); false: one fixed view box over all frames.
  bool follow_root = true;
  void validate() const;  // throws Error
};

struct LabeledClip {
  std::string label;  // drawn above the clip's drawings
  const Clip* clip = nullptr;
  std::string source;  // the file, for errors ("" : the label)
};

// The frame numbers the settings give for a clip of `frames` frames at `fps`
// (`gif`: the GIF's default step). Throws Error for a range outside the clip.
std::vector<int> frames_drawn(const RenderSettings& settings, int frames, double fps, bool gif);

// A PNG: one row per clip, one column per frame drawn (labelled with the
// frame number).
std::string render_png(const std::vector<LabeledClip>& clips, const RenderSettings& settings);
// An animated GIF: the clips side by side, one GIF frame per frame drawn
// (the first clip's frames set the count; shorter clips hold their last).
std::string render_gif(const std::vector<LabeledClip>& clips, const RenderSettings& settings);

}  // namespace motiongen::render
