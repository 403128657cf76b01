// Recognition of one clip as read for a model (an AMC on the model's
// skeleton, or a rig retargeted onto it) under a decision rule, and the
// result in the form `motiongen recognize --json` prints (the Python
// package's Recognition reads the same fields).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "motiongen/discriminator/model.h"
#include "motiongen/discriminator/recognizer.h"
#include "motiongen/retarget/rig_clip.h"

namespace motiongen::discriminator {

struct ClipRecognition {
  Recognition recognition;
  Rule rule = Rule::calibrated;
  bool accepted = false;
  std::string style;  // the style the rule names, accepted or not
  // The model's bones with DOF the rig does not show, and the crucial joints
  // that therefore did not vote (empty for an AMC).
  std::vector<std::string> unmapped_bones, hidden_crucial_joints;
  int crucial_dof = 0;  // crucial DOF that voted
};

// Bones the rig does not show (unmapped, or static on every frame) leave the
// vote (without_bones). An Error without a file gets `input.file`.
ClipRecognition recognize_clip(const Model& model, const retarget::RigClip& input, Rule rule, int threads = 1);

// file, style (null when not accepted), accepted, nearest_style, rule, votes,
// distances (per style: mean per-cell DTW distance of its nearest template set), threshold, paper, calibrated, windows,
// rig, unmapped_bones, static_bones, frames_read, frames_dropped: the fields docs/cli.md lists.
nlohmann::json recognition_json(const Model& model, const ClipRecognition& r, const retarget::RigClip& input);

}  // namespace motiongen::discriminator
