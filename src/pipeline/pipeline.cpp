// The Fig. 1 pipeline: recognise, then generate in the recognised (or forced) style.
#include "motiongen/pipeline/pipeline.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"
#include "motiongen/recognition/recognizer.h"

namespace motiongen::pipeline {

void PipelineSettings::validate() const {
  if (frames <= 0) throw Error("the frames to generate must be positive");
  if (threads < 1) throw Error("recognition needs at least one thread");
}

Clip load_amc_clip(const std::string& path, const std::string& asf, int frames, const std::string& frames_name) {
  LoadOptions options;
  if (!asf.empty()) options.asf = asf;
  Clip clip = load_motion(path, options);
  if (clip.skeleton()->convention() != Convention::acclaim) throw Error("the seed clip must be an AMC", path);
  if (frames > 0) {
    if (frames > clip.frames())
      throw Error(frames_name + " " + std::to_string(frames) + " exceeds the clip's " + std::to_string(clip.frames()) +
                      " frames",
                  path);
    clip = frame_range(clip, 0, frames);
  }
  return clip;
}

retarget::RigClip load_user_clip(const std::string& path, const std::string& asf, double input_fps,
                                 const retarget::RigOptions& rig, std::shared_ptr<const Skeleton> model) {
  LoadOptions options;
  if (input_fps > 0) options.fps = input_fps;
  Clip clip;
  if (!asf.empty() && extension_of(path) == "amc") {
    options.asf = asf;
    clip = load_motion(path, options);
  } else {
    clip = load_motion(path, options);
    if (!asf.empty()) model = load_asf(asf);
  }
  return retarget::for_model(std::move(clip), path, std::move(model), rig);
}

Continuation continue_clip(const retarget::RigClip& input,
                           const std::vector<std::pair<const generator::Model*, int>>& parts) {
  if (parts.empty()) throw Error("nothing to generate");
  const double clip_fps = input.model.fps(), model_fps = parts.front().first->fps();
  const bool other_rate = std::abs(clip_fps - model_fps) > 1e-6;
  const Clip seed = other_rate ? resample(input.model, model_fps) : input.model;
  std::vector<std::pair<const generator::Model*, int>> at_model_rate;
  int frames = 0;
  for (const auto& [m, n] : parts) {
    at_model_rate.emplace_back(m, std::max(1, static_cast<int>(std::lround(n * model_fps / clip_fps))));
    frames += n;
  }
  const Clip out = generator::generate_sequence(seed, at_model_rate);
  const Clip fresh = frame_range(out, seed.frames(), out.frames() - seed.frames());
  Continuation c;
  Clip fresh_clip_rate = other_rate ? resample(fresh, clip_fps) : fresh;
  if (fresh_clip_rate.frames() > frames) fresh_clip_rate = frame_range(fresh_clip_rate, 0, frames);
  c.model = concat_frames(input.model, fresh_clip_rate);
  if (input.retargeter) {
    Clip rig_new = retarget::to_input_rig(input, fresh);
    if (rig_new.frames() > frames) rig_new = frame_range(rig_new, 0, frames);
    c.rig = concat_frames(input.rig, rig_new);
  } else {
    c.rig = c.model;
  }
  c.frames_generated = c.model.frames() - input.model.frames();
  return c;
}

namespace {

// Recognition by a recognizer file (a method chosen by inner cross-validation).
void recognize_by_recognizer(const PipelineSettings& settings, PipelineResult& result) {
  const recognition::Recognizer rec = recognition::load_recognizer(settings.discriminator, settings.threads);
  result.read = load_user_clip(settings.clip, settings.asf, settings.input_fps, settings.rig, rec.skeleton);
  result.input = result.read.model;
  result.styles = rec.styles();
  result.method = rec.method->spec().label();
  try {
    const recognition::RecognizerResult r = rec.recognize(result.input);
    result.scores = r.scores.score;
    result.limit = r.limit;
    result.accepted = r.accepted;
    result.nearest_style = r.style;
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(e.reason(), settings.clip);
  }
}

// Recognition by a discriminator model file (the paper's votes).
void recognize_by_discriminator(const PipelineSettings& settings, PipelineResult& result) {
  const discriminator::Model disc = discriminator::load(settings.discriminator);
  result.read = load_user_clip(settings.clip, settings.asf, settings.input_fps, settings.rig, disc.skeleton);
  result.input = result.read.model;
  result.styles = disc.styles;
  result.rule = settings.rule;
  try {
    const bool hides = !result.read.hidden_bones().empty();
    result.recognition = discriminator::recognize(
        !hides ? disc : discriminator::without_bones(disc, result.read.unmapped_bones(), result.read.static_bones),
        result.input, settings.threads);
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(e.reason(), settings.clip);
  }
  result.accepted = result.recognition.accepted(settings.rule);
  result.nearest_style = disc.styles[static_cast<std::size_t>(result.recognition.style(settings.rule))];
}

}  // namespace

PipelineResult run_pipeline(const PipelineSettings& settings) {
  settings.validate();
  const bool recognizer = recognition::is_recognizer_file(settings.discriminator);
  if (recognizer && settings.rule_given)
    throw Error("a rule applies to discriminator models; a recognizer decides by its own limits",
                settings.discriminator);
  PipelineResult result;
  result.file = settings.clip;
  if (recognizer)
    recognize_by_recognizer(settings, result);
  else
    recognize_by_discriminator(settings, result);
  const generator::Bank bank = generator::load_bank(settings.bank);
  result.forced_style = settings.style;
  const std::string use = !settings.style.empty() ? settings.style : result.accepted ? result.nearest_style : "";
  if (use.empty()) return result;
  const generator::Model* model = bank.find(use);
  if (!model) {
    throw Error("no generator of style '" + use + "' in the bank (it has: " + bank.style_list() + ")", settings.bank);
  }
  const Continuation c = continue_clip(result.read, {{model, settings.frames}});
  result.output = c.model;
  result.rig_output = c.rig;
  result.style_generated = use;
  return result;
}

std::string result_json(const PipelineResult& result, const std::string& output_file, bool record) {
  nlohmann::json out;
  out["file"] = result.file;
  out["style"] = result.accepted ? nlohmann::json(result.nearest_style) : nlohmann::json(nullptr);
  out["accepted"] = result.accepted;
  out["nearest_style"] = result.nearest_style;
  const auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  if (result.method.empty()) {
    nlohmann::json votes = nlohmann::json::object();
    for (std::size_t i = 0; i < result.styles.size(); ++i) votes[result.styles[i]] = result.recognition.votes[i];
    out["rule"] = discriminator::rule_name(result.rule);
    out["votes"] = votes;
  } else {
    nlohmann::json scores = nlohmann::json::object();
    for (std::size_t i = 0; i < result.styles.size(); ++i) scores[result.styles[i]] = number(result.scores[i]);
    out["method"] = result.method;
    out["scores"] = scores;
    out["limit"] = number(result.limit);
  }
  out["rig"] = result.read.retargeter ? nlohmann::json(result.read.map_name()) : nlohmann::json(nullptr);
  out["unmapped_bones"] = result.read.unmapped_bones();
  out["static_bones"] = result.read.static_bones;
  out["frames_read"] = result.read.frames_read;
  out["frames_dropped"] = result.read.frames_dropped;
  out["fps"] = result.input.fps();
  if (!result.forced_style.empty()) out["forced_style"] = result.forced_style;
  if (result.style_generated.empty()) {
    out["frames_generated"] = 0;
    out["frames_written"] = 0;
    out["output"] = nullptr;
  } else {
    out["style_generated"] = result.style_generated;
    out["frames_generated"] = result.frames_generated();
    const bool in_rig = result.read.retargeter && extension_of(output_file) == "bvh";
    out["frames_written"] = in_rig ? result.rig_output.frames() : result.output.frames();
    out["output"] = output_file;
  }
  if (!record) return out.dump();
  out["style"] = result.style_generated;
  return out.dump(2) + "\n";
}

}  // namespace motiongen::pipeline
