// A user's clip as a model sees it, and the model's new frames back in the
// user's rig: what every command that takes a clip does with a BVH (or an
// ASF with other bone names) before recognising, continuing or repairing it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "motiongen/mocap/clip.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/retarget/retarget.h"

namespace motiongen::retarget {

// The rig options of the CLI (--map, --rest, --up, --scale).
struct RigOptions {
  std::string map_file;         // "" : the built-in map detected from the joint names
  std::string rest_file;        // "" : the rig's OFFSET pose; else a BVH of the rig whose first frame is the rest
  std::optional<int> up_axis;   // 1 (y) or 2 (z); default detected
  std::optional<double> scale;  // rig units -> model units; default the ratio of the rest leg lengths
  bool drop_rest_frame = true;  // drop a leading rest/T-pose frame (leading_rest_frames)
};

struct RigClip {
  std::string file;
  Clip rig;    // the clip as read, less a dropped rest frame
  Clip model;  // the motion on the model's skeleton, at the clip's own rate
  // Null when the clip already has the model's bones (an AMC): then
  // `model` is `rig`.
  std::shared_ptr<const Retargeter> retargeter;
  int frames_read = 0;
  int frames_dropped = 0;
  std::vector<std::string> notes;  // what was done that the user should know
  // Mapped model bones whose rig joints hold the same rotation on every
  // frame (joints the capture did not track: fingers, a fixed head); the
  // clip shows nothing of them.
  std::vector<std::string> static_bones;
  // Model bones with DOF the rig does not show (empty for an AMC).
  std::vector<std::string> unmapped_bones() const;
  std::string map_name() const;  // "" for an AMC
  // What recognition cannot see: the unmapped and the static bones.
  std::vector<std::string> hidden_bones() const;
};

// Whether a clip already carries every channel of the model's skeleton by
// name (an AMC of a CMU or HDM05 ASF for a CMU-trained model).
bool has_model_channels(const Clip& clip, const Skeleton& model);

// `clip` (read from `file`) for a model whose skeleton is `model`: as it is
// when it has the model's channels, else retargeted through a skeleton map
// (`options`). Throws Error naming `file` when no map fits, when the model
// skeleton is unknown (null) for a clip that needs one, or when the rest
// file does not have the rig's channels.
RigClip for_model(Clip clip, const std::string& file, std::shared_ptr<const Skeleton> model,
                  const RigOptions& options = {});

// Carries every clip that lacks the model's channels (a BVH row of a
// manifest, DatasetFilter::with_bvh) onto `model` (null: the skeleton of
// the first clip that is an ASF's) through its rig's detected map, at its
// own rate; the others are kept. Throws Error naming the file.
void onto_model(std::vector<DatasetClip>& clips, std::shared_ptr<const Skeleton> model = nullptr,
                const RigOptions& options = {});

// New frames on the model's skeleton (any rate) as frames of the input's
// rig at the input's rate, joints the model does not drive holding the
// input's last frame, driven joints keeping what the model could not hold
// of it (Retargeter::to_rig's hold_model). For an AMC input: resampled to
// its rate only.
Clip to_input_rig(const RigClip& input, const Clip& model_frames);

}  // namespace motiongen::retarget
