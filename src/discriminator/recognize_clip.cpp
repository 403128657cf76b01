#include "motiongen/discriminator/recognize_clip.h"

#include <algorithm>

#include "motiongen/mocap/error.h"

namespace motiongen::discriminator {

ClipRecognition recognize_clip(const Model& model, const retarget::RigClip& input, Rule rule, int threads) {
  ClipRecognition out;
  out.rule = rule;
  out.unmapped_bones = input.unmapped_bones();
  const bool hides = !input.hidden_bones().empty();
  Model seen;
  try {
    if (hides) seen = without_bones(model, out.unmapped_bones, input.static_bones);
    out.recognition = recognize(hides ? seen : model, input.model, threads);
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(e.reason(), input.file);
  }
  const Model& used = hides ? seen : model;
  for (const std::string& j : model.crucial_joints)
    if (std::find(used.crucial_joints.begin(), used.crucial_joints.end(), j) == used.crucial_joints.end())
      out.hidden_crucial_joints.push_back(j);
  out.crucial_dof = static_cast<int>(used.crucial_channels.size());
  out.accepted = out.recognition.accepted(rule);
  out.style = model.styles[static_cast<std::size_t>(out.recognition.style(rule))];
  return out;
}

nlohmann::json recognition_json(const Model& model, const ClipRecognition& c, const retarget::RigClip& input) {
  const Recognition& r = c.recognition;
  const auto style_of = [&](int i) { return model.styles[static_cast<std::size_t>(i)]; };
  nlohmann::json j;
  j["file"] = input.file;
  j["style"] = c.accepted ? nlohmann::json(c.style) : nlohmann::json(nullptr);
  j["accepted"] = c.accepted;
  j["nearest_style"] = c.style;
  j["rule"] = rule_name(c.rule);
  nlohmann::json votes = nlohmann::json::object();
  for (std::size_t i = 0; i < model.styles.size(); ++i) votes[model.styles[i]] = r.votes[i];
  j["votes"] = votes;
  nlohmann::json distances = nlohmann::json::object();
  for (std::size_t i = 0; i < model.styles.size() && i < r.style_distance.size(); ++i)
    distances[model.styles[i]] = r.style_distance[i];
  j["distances"] = distances;
  // Calibrated: the votes the nearest style needs at this distance.
  j["threshold"] = c.rule == Rule::paper ? r.paper_threshold : calibrated_vote_threshold(model, r);
  j["paper"] = {{"accepted", r.accepted_paper}, {"threshold", r.paper_threshold}};
  j["paper"]["style"] = style_of(r.best);
  j["calibrated"] = {
      {"accepted", r.accepted_calibrated}, {"style", style_of(r.nearest)}, {"agreement", r.nearest_agreement},
      {"distance", r.nearest_distance},    {"novelty", r.novelty},         {"max_novelty", model.novelty_limit}};
  if (model.legacy_rule) {  // a version-1 model decides with these
    j["calibrated"].erase("novelty");
    j["calibrated"].erase("max_novelty");
    j["calibrated"]["min_agreement"] = model.agreement_threshold;
    j["calibrated"]["max_distance"] = model.distance_limit[static_cast<std::size_t>(r.nearest)];
  }
  nlohmann::json wins = nlohmann::json::array();
  for (const auto& w : r.window_votes) {
    nlohmann::json wv = nlohmann::json::object();
    for (std::size_t i = 0; i < model.styles.size(); ++i) wv[model.styles[i]] = w.votes[i];
    wins.push_back({{"start", w.start}, {"style", style_of(w.style)}, {"votes", wv}});
  }
  j["windows"] = wins;
  j["rig"] = input.retargeter ? nlohmann::json(input.map_name()) : nlohmann::json(nullptr);
  j["unmapped_bones"] = c.unmapped_bones;
  j["static_bones"] = input.static_bones;
  j["frames_read"] = input.frames_read;
  j["frames_dropped"] = input.frames_dropped;
  return j;
}

}  // namespace motiongen::discriminator
