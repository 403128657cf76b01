#include <algorithm>
#include <cmath>
#include <map>

#include "discriminator/crucial_joints.h"
#include "discriminator/training_features.h"
#include "motiongen/discriminator/model.h"
#include "motiongen/mocap/error.h"

namespace motiongen::discriminator {

int Model::first_set(int style) const {
  const auto it = std::find(template_style.begin(), template_style.end(), style);
  return it == template_style.end() ? -1 : static_cast<int>(it - template_style.begin());
}

Model without_bones(const Model& model, const std::vector<std::string>& hidden,
                    const std::vector<std::string>& hidden_if_any_left) {
  if (!hidden_if_any_left.empty()) {
    std::vector<std::string> all = hidden;
    all.insert(all.end(), hidden_if_any_left.begin(), hidden_if_any_left.end());
    try {
      return without_bones(model, all);
    } catch (const Error&) {  // nothing would be left: vote on the static ones too
    }
  }
  const auto is_hidden = [&](const std::string& joint) {
    return std::find(hidden.begin(), hidden.end(), joint) != hidden.end();
  };
  Model m = model;
  m.crucial_channels.clear();
  for (int c : model.crucial_channels)
    if (!is_hidden(joint_of(model.channels[static_cast<std::size_t>(c)]))) m.crucial_channels.push_back(c);
  m.crucial_joints.erase(std::remove_if(m.crucial_joints.begin(), m.crucial_joints.end(), is_hidden),
                         m.crucial_joints.end());
  if (m.crucial_channels.empty()) {
    std::string list;
    for (const std::string& j : model.crucial_joints) list += (list.empty() ? "" : ", ") + j;
    throw Error("the clip shows none of the model's crucial joints (" + list + ")");
  }
  if (m.crucial_channels.size() != model.crucial_channels.size()) pack_templates(m);
  return m;
}

Clip feature_clip(const Clip& clip, const Settings& settings) {
  Clip f = features::extract(clip, settings.features);
  if (settings.center) features::center_channels(f);
  if (settings.root_motion) f = concat_channels(f, features::root_motion(clip));
  return f;
}

Clip model_features(const Model& model, const Clip& clip) {
  const bool other_rate = std::abs(clip.fps() - model.fps) > 1e-6;
  Clip f = feature_clip(other_rate ? resample(clip, model.fps) : clip, model.settings);
  if (f.channel_names() != model.channels) {
    std::vector<std::string> names = model.channels;
    f = select_channels(f, names);  // throws naming a missing channel
  }
  model.normalizer.apply(f);
  return f;
}

TrainingFeatures training_features(const std::vector<TrainingClip>& input, Model& model) {
  std::map<std::string, int> style_index;
  for (std::size_t i = 0; i < model.styles.size(); ++i) style_index[model.styles[i]] = static_cast<int>(i);
  TrainingFeatures out;
  for (const TrainingClip& tc : input) {
    const auto it = style_index.find(tc.style);
    if (it == style_index.end()) continue;
    if (out.clips.empty()) model.fps = tc.clip.fps();
    const Clip c = std::abs(tc.clip.fps() - model.fps) > 1e-6 ? resample(tc.clip, model.fps) : tc.clip;
    out.clips.push_back(feature_clip(c, model.settings));
    out.style.push_back(it->second);
    out.subject.push_back(tc.subject);
  }
  for (std::size_t i = 0; i < model.styles.size(); ++i)
    if (std::find(out.style.begin(), out.style.end(), static_cast<int>(i)) == out.style.end())
      throw Error("no training clip of style '" + model.styles[i] + "'");
  model.channels = out.clips[0].channel_names();
  std::vector<const Clip*> ptrs;
  for (const Clip& c : out.clips) ptrs.push_back(&c);
  model.normalizer.fit(ptrs);
  for (Clip& c : out.clips) model.normalizer.apply(c);
  return out;
}

}  // namespace motiongen::discriminator
