#include "motiongen/retarget/rig_clip.h"

#include <cmath>

#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/error.h"

namespace motiongen::retarget {

std::vector<std::string> RigClip::unmapped_bones() const {
  return retargeter ? retargeter->unmapped_bones() : std::vector<std::string>{};
}

std::vector<std::string> RigClip::hidden_bones() const {
  std::vector<std::string> out = unmapped_bones();
  out.insert(out.end(), static_bones.begin(), static_bones.end());
  return out;
}

std::string RigClip::map_name() const { return retargeter ? retargeter->map().name : std::string(); }

bool has_model_channels(const Clip& clip, const Skeleton& model) {
  if (!clip.skeleton() || clip.skeleton()->convention() != Convention::acclaim) return false;
  for (const std::string& name : model.channel_names())
    if (clip.find_channel(name) < 0) return false;
  return true;
}

RigClip for_model(Clip clip, const std::string& file, std::shared_ptr<const Skeleton> model,
                  const RigOptions& options) {
  RigClip out;
  out.file = file;
  out.frames_read = clip.frames();
  if (model ? has_model_channels(clip, *model) : clip.skeleton()->convention() == Convention::acclaim) {
    out.rig = clip;
    out.model = std::move(clip);
    return out;
  }
  if (!model)
    throw Error(
        "the model holds no skeleton to retarget this rig onto (it was saved by an older motiongen): "
        "pass --asf SKELETON.asf, the ASF it was trained on",
        file);
  try {
    Settings settings;
    settings.up_axis = options.up_axis;
    settings.scale = options.scale;
    if (!options.rest_file.empty()) {
      const Clip rest = load_bvh(options.rest_file);
      if (rest.channel_names() != clip.channel_names())
        throw Error("the rest pose's joints and channels are not this rig's", options.rest_file);
      if (rest.frames() < 1) throw Error("the rest pose file has no frame", options.rest_file);
      settings.rest_frame.assign(rest.row(0), rest.row(0) + rest.channels());
    }
    RigMap map = options.map_file.empty() ? detect_map_or_throw(*clip.skeleton(), file)
                                          : load_map(options.map_file, *clip.skeleton());
    if (options.drop_rest_frame && leading_rest_frames(clip, settings.rest_frame) > 0) {
      clip = frame_range(clip, 1, clip.frames() - 1);
      out.frames_dropped = 1;
      out.notes.push_back("dropped frame 1, a rest pose before the motion");
    }
    out.retargeter = std::make_shared<const Retargeter>(model, clip.skeleton(), std::move(map), settings);
    for (const std::string& n : out.retargeter->notes()) out.notes.push_back(n);
    out.model = out.retargeter->to_model(clip);
    if (clip.frames() >= 2)
      for (const MapEntry& e : out.retargeter->map().entries) {
        const Bone& joint = clip.skeleton()->bone(clip.skeleton()->find_bone(e.joint));
        const int b = model->find_bone(e.bone);
        bool moves = false;  // a joint without rotation channels never moves
        for (std::size_t d = 0; d < joint.dofs.size(); ++d) {
          if (!is_rotation(joint.dofs[d])) continue;
          const int c = joint.first_channel + static_cast<int>(d);
          for (int f = 1; f < clip.frames() && !moves; ++f) moves = clip.at(f, c) != clip.at(0, c);
        }
        bool model_rotates = false;
        for (Dof d : model->bone(b).dofs) model_rotates = model_rotates || is_rotation(d);
        if (!moves && model_rotates && b > 0) out.static_bones.push_back(e.bone);
      }
    out.rig = std::move(clip);
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(e.reason(), file);
  }
  return out;
}

void onto_model(std::vector<DatasetClip>& clips, std::shared_ptr<const Skeleton> model, const RigOptions& options) {
  if (!model)
    for (const DatasetClip& c : clips)
      if (c.clip.skeleton()->convention() == Convention::acclaim) {
        model = c.clip.skeleton();
        break;
      }
  for (DatasetClip& c : clips) {
    if (model && has_model_channels(c.clip, *model)) continue;
    if (!model)
      throw Error("a manifest's BVH rows are carried onto the skeleton of its AMC rows, and it lists none of those",
                  c.row ? c.row->path : std::string());
    RigOptions o = options;
    o.drop_rest_frame = true;
    c.clip = for_model(std::move(c.clip), c.row ? c.row->path : std::string(), model, o).model;
  }
}

Clip to_input_rig(const RigClip& input, const Clip& model_frames) {
  const double fps = input.rig.fps();
  const bool other_rate = std::abs(model_frames.fps() - fps) > 1e-6;
  if (!input.retargeter) return other_rate ? resample(model_frames, fps) : model_frames;
  std::vector<float> hold, hold_model;
  if (input.rig.frames() > 0) {
    const int last = input.rig.frames() - 1;
    hold.assign(input.rig.row(last), input.rig.row(last) + input.rig.channels());
    hold_model.assign(input.model.row(last), input.model.row(last) + input.model.channels());
  }
  Clip rig =
      input.retargeter->to_rig(model_frames, hold.empty() ? nullptr : &hold, hold.empty() ? nullptr : &hold_model);
  return other_rate ? resample(rig, fps) : rig;
}

}  // namespace motiongen::retarget
