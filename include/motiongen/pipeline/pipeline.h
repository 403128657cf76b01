// The multi-task pipeline of the paper's Fig. 1: the discriminator names a
// clip's style (or says "not in the database"), and the generator of that
// style from a bank continues the clip.
#pragma once

#include <string>
#include <vector>

#include "motiongen/discriminator/discriminator.h"
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/clip.h"

namespace motiongen::pipeline {

struct PipelineSettings {
  std::string clip;           // the AMC clip to recognise and continue
  std::string asf;            // its skeleton; "" : found as load_motion finds it
  std::string discriminator;  // discriminator model file
  std::string bank;           // folder of generator models (load_bank)
  int frames = 0;             // new frames to generate, at the clip's rate (> 0)
  // "" : continue in the recognised style, nothing when the clip is not in
  // the database; else always continue in this style.
  std::string style;
  discriminator::Rule rule = discriminator::Rule::calibrated;  // which rule accepts and names the style
  int threads = 1;                                             // recognition threads
  void validate() const;                                       // throws Error
};

struct PipelineResult {
  std::string file;                 // PipelineSettings::clip
  std::vector<std::string> styles;  // the discriminator's styles
  discriminator::Recognition recognition;
  discriminator::Rule rule = discriminator::Rule::calibrated;
  bool accepted = false;        // the rule accepted the clip as one of `styles`
  std::string nearest_style;    // the style the rule names (accepted or not)
  std::string forced_style;     // PipelineSettings::style
  std::string style_generated;  // "" : nothing generated
  Clip input;                   // the clip as read
  Clip output;                  // the clip followed by the new frames (empty when nothing was generated)
  int frames_generated() const { return style_generated.empty() ? 0 : output.frames() - input.frames(); }
};

// Loads the clip (an AMC), the discriminator and the bank, recognises the
// clip and continues it. Throws Error (naming the file) when one cannot be
// read, the clip is not an AMC, or the bank has no model of the style to
// generate.
PipelineResult run_pipeline(const PipelineSettings& settings);

// The result as `motiongen run --json` prints it (one line): file, style (null
// when not accepted), accepted, nearest_style, rule, votes, forced_style (when
// forced), style_generated, frames_generated, frames_written and output
// (`output_file`, null when nothing was generated). `record`: the record
// written beside the output instead (indented, a final newline), whose style
// is the one generated.
std::string result_json(const PipelineResult& result, const std::string& output_file, bool record = false);

// Reads an AMC clip (the pipeline's input, a generator's seed): its first
// `frames` frames (0: all). Throws Error for another format or too few frames.
Clip load_amc_clip(const std::string& path, const std::string& asf, int frames = 0,
                   const std::string& frames_name = "seed frames");  // names `frames` in the error

}  // namespace motiongen::pipeline
