// The multi-task pipeline of the paper's Fig. 1: the discriminator names a
// clip's style (or says "not in the database"), and the generator of that
// style from a bank continues the clip.
#pragma once

#include <string>
#include <vector>

#include "motiongen/discriminator/discriminator.h"
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/clip.h"
#include "motiongen/retarget/rig_clip.h"

namespace motiongen::pipeline {

struct PipelineSettings {
  std::string clip;           // the clip to recognise and continue: an AMC, or a BVH of any mapped rig
  std::string asf;            // an AMC's skeleton, or the ASF to retarget a rig onto; "" : found / the model's
  double input_fps = 0;       // an AMC's frame rate (0: its '# fps' comment, else 120)
  retarget::RigOptions rig;   // how a rig is mapped and retargeted
  std::string discriminator;  // discriminator model file, or a recognizer file (recognition/recognizer.h)
  std::string bank;           // folder of generator models (load_bank)
  int frames = 0;             // new frames to generate, at the clip's rate (> 0)
  // "" : continue in the recognised style, nothing when the clip is not in
  // the database; else always continue in this style.
  std::string style;
  discriminator::Rule rule = discriminator::Rule::calibrated;  // which rule accepts and names the style
  bool rule_given = false;  // the rule was asked for (an error with a recognizer, which has its own limits)
  int threads = 1;          // recognition threads
  void validate() const;    // throws Error
};

struct PipelineResult {
  std::string file;                        // PipelineSettings::clip
  std::vector<std::string> styles;         // the discriminator's styles
  discriminator::Recognition recognition;  // a discriminator model's (empty for a recognizer)
  std::string method;                      // a recognizer's method ("" for a discriminator model)
  std::vector<double> scores;              // a recognizer's score per style
  double limit = 0;                        // a recognizer's limit for nearest_style
  discriminator::Rule rule = discriminator::Rule::calibrated;
  bool accepted = false;        // the rule accepted the clip as one of `styles`
  std::string nearest_style;    // the style the rule names (accepted or not)
  std::string forced_style;     // PipelineSettings::style
  std::string style_generated;  // "" : nothing generated
  retarget::RigClip read;       // the clip as read, and on the model's skeleton
  Clip input;                   // the clip on the model's skeleton (read.model)
  Clip output;                  // the clip followed by the new frames (empty when nothing was generated)
  Clip rig_output;              // the same in the input's rig (== output for an AMC)
  int frames_generated() const { return style_generated.empty() ? 0 : output.frames() - input.frames(); }
};

// Loads the clip (an AMC), the discriminator and the bank, recognises the
// clip and continues it. Throws Error (naming the file) when one cannot be
// read, the clip is not an AMC, or the bank has no model of the style to
// generate.
PipelineResult run_pipeline(const PipelineSettings& settings);

// The result as `motiongen run --json` prints it (one line): file, style (null
// when not accepted), accepted, nearest_style, rule and votes (a discriminator model) or method, scores and limit (a
// recognizer), forced_style (when forced), style_generated, frames_generated, frames_written and output
// (`output_file`, null when nothing was generated). `record`: the record
// written beside the output instead (indented, a final newline), whose style
// is the one generated.
std::string result_json(const PipelineResult& result, const std::string& output_file, bool record = false);

// Reads a user's clip: an AMC (with `asf`, else found), or a BVH of any
// mapped rig retargeted onto `model` (`asf`, when given, replaces `model`).
retarget::RigClip load_user_clip(const std::string& path, const std::string& asf, double input_fps,
                                 const retarget::RigOptions& rig, std::shared_ptr<const Skeleton> model);

// The clip followed by new frames: the parts' frames count at the clip's
// rate; the models run at their own rate (the clip resampled to it and the
// new frames back). `model`: on the model's skeleton; `rig`: in the input's
// rig (the input's own frames untouched; == model for an AMC).
struct Continuation {
  Clip model, rig;
  int frames_generated = 0;  // at the clip's rate
};
Continuation continue_clip(const retarget::RigClip& input,
                           const std::vector<std::pair<const generator::Model*, int>>& parts);

// Reads an AMC clip (the pipeline's input, a generator's seed): its first
// `frames` frames (0: all). Throws Error for another format or too few frames.
Clip load_amc_clip(const std::string& path, const std::string& asf, int frames = 0,
                   const std::string& frames_name = "seed frames");  // names `frames` in the error

}  // namespace motiongen::pipeline
