// The Fig. 1 pipeline: recognise, then generate in the recognised (or forced) style.
#include "motiongen/pipeline/pipeline.h"

#include <nlohmann/json.hpp>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/motion_file.h"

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

PipelineResult run_pipeline(const PipelineSettings& settings) {
  settings.validate();
  const discriminator::Model disc = discriminator::load(settings.discriminator);
  const generator::Bank bank = generator::load_bank(settings.bank);
  PipelineResult result;
  result.file = settings.clip;
  result.input = load_amc_clip(settings.clip, settings.asf);
  result.styles = disc.styles;
  result.rule = settings.rule;
  result.recognition = discriminator::recognize(disc, result.input, settings.threads);
  result.accepted = result.recognition.accepted(settings.rule);
  result.nearest_style = disc.styles[static_cast<std::size_t>(result.recognition.style(settings.rule))];
  result.forced_style = settings.style;
  const std::string use = !settings.style.empty() ? settings.style : result.accepted ? result.nearest_style : "";
  if (use.empty()) return result;
  const generator::Model* model = bank.find(use);
  if (!model) {
    throw Error("no generator of style '" + use + "' in the bank (it has: " + bank.style_list() + ")", settings.bank);
  }
  result.output = generator::generate_sequence(result.input, {{model, settings.frames}});
  result.style_generated = use;
  return result;
}

std::string result_json(const PipelineResult& result, const std::string& output_file, bool record) {
  nlohmann::json votes = nlohmann::json::object();
  for (std::size_t i = 0; i < result.styles.size(); ++i) votes[result.styles[i]] = result.recognition.votes[i];
  nlohmann::json out;
  out["file"] = result.file;
  out["style"] = result.accepted ? nlohmann::json(result.nearest_style) : nlohmann::json(nullptr);
  out["accepted"] = result.accepted;
  out["nearest_style"] = result.nearest_style;
  out["rule"] = discriminator::rule_name(result.rule);
  out["votes"] = votes;
  if (!result.forced_style.empty()) out["forced_style"] = result.forced_style;
  if (result.style_generated.empty()) {
    out["frames_generated"] = 0;
    out["frames_written"] = 0;
    out["output"] = nullptr;
  } else {
    out["style_generated"] = result.style_generated;
    out["frames_generated"] = result.frames_generated();
    out["frames_written"] = result.output.frames();
    out["output"] = output_file;
  }
  if (!record) return out.dump();
  out["style"] = result.style_generated;
  return out.dump(2) + "\n";
}

}  // namespace motiongen::pipeline
