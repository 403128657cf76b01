// Training: the stages in order (features, samples, templates, folds,
// crucial joints, calibration, packing), and the automatic short-crop choice.
#include "motiongen/discriminator/train.h"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "discriminator/calibration.h"
#include "discriminator/crucial_joints.h"
#include "discriminator/samples.h"
#include "discriminator/template_sets.h"
#include "discriminator/training_features.h"
#include "motiongen/discriminator/packed_templates.h"
#include "motiongen/mocap/error.h"

namespace motiongen::discriminator {

namespace {

void say(const Progress& progress, const std::string& message) {
  if (progress) progress(message);
}

std::string templates_message(const Model& model, const TrainingSamples& samples, std::size_t clips) {
  const std::vector<Sample>& material = samples.material();
  return "templates (" + method_name(model.settings.method) + "): " + std::to_string(model.styles.size()) +
         " styles x " + std::to_string(model.channels.size()) + " DOF from " + std::to_string(material.size()) +
         " windows" +
         (material.size() != samples.windows.size()
              ? " (clips shorter than a window as crops of " + std::to_string(model.settings.short_crop) + " frames)"
              : "") +
         " of " + std::to_string(clips) + " clips";
}

// One model with the settings as they are (short_crop not auto).
Model train_one(const std::vector<TrainingClip>& input, const std::vector<std::string>& styles,
                const Settings& settings, const Progress& progress) {
  if (styles.size() < 2) throw Error("a discriminator needs at least two styles");
  Model model;
  model.settings = settings;
  model.styles = styles;
  const TrainingFeatures features = training_features(input, model);
  const TrainingSamples samples = cut_training_samples(features.clips, features.style, settings);
  model.diagnostics.training_clips = static_cast<int>(features.clips.size());
  model.diagnostics.training_windows = static_cast<int>(samples.windows.size());
  const int style_count = static_cast<int>(model.styles.size());
  const int channel_count = static_cast<int>(model.channels.size());

  say(progress, templates_message(model, samples, features.clips.size()));
  TemplateSets sets = build_templates(pointers(samples.material()), style_count, channel_count, settings);
  model.templates = std::move(sets.templates);
  model.template_style = std::move(sets.style);

  // Out-of-fold data for Alg. 2 (when asked) and the calibrated rule:
  // templates rebuilt without the held-out clips.
  const Folds folds = assign_folds(features.style, features.subject, settings.calibration_folds);
  model.diagnostics.calibration = folds.description();
  say(progress, "calibration: " + model.diagnostics.calibration);
  const FoldTemplates fold_templates = build_fold_templates(folds, samples, style_count, channel_count, settings);

  say(progress, "crucial joints (Alg. 2)");
  choose_crucial_joints(pointers(samples.windows), fold_templates, model);
  say(progress, model.diagnostics.crucial_rule);

  const std::size_t scored = calibrate_novelty(fold_templates, features.style, model);
  say(progress, "calibrated: novelty (distance / vote share) <= " + std::to_string(model.novelty_limit) + " (" +
                    std::to_string(scored) + " out-of-fold clips)");
  pack_templates(model);
  return model;
}

// Whether a clip of a trained style is shorter than a window, counted at
// the model's rate (the first trained clip's, as train_one resamples to it).
bool any_clip_shorter_than_window(const std::vector<TrainingClip>& input, const std::vector<std::string>& styles,
                                  const Settings& settings) {
  bool any_short = false;
  double model_fps = 0;
  for (const TrainingClip& tc : input) {
    if (std::find(styles.begin(), styles.end(), tc.style) == styles.end()) continue;
    if (model_fps <= 0) model_fps = tc.clip.fps();
    const double frames = tc.clip.frames() * (tc.clip.fps() > 0 ? model_fps / tc.clip.fps() : 1.0);
    any_short = any_short || frames < settings.window;
  }
  return any_short;
}

std::string out_of_fold_summary(const Model& m) {
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.3f", m.diagnostics.oof_ratio);
  return std::to_string(m.diagnostics.oof_correct) + "/" + std::to_string(m.diagnostics.oof_clips) +
         " out-of-fold clips named right, own/other distance " + ratio;
}

// Settings::kAutoShortCrop: crops of kAutoShortCropFrames and whole clips
// both trained, the better out-of-fold model kept; one training only when no
// clip is shorter than a window or the crops are not shorter than it.
Model train_choosing_short_crop(const std::vector<TrainingClip>& input, const std::vector<std::string>& styles,
                                const Settings& settings, const Progress& progress) {
  const bool any_short = any_clip_shorter_than_window(input, styles, settings);
  Settings off = settings;
  off.short_crop = 0;
  if (!any_short || Settings::kAutoShortCropFrames >= settings.window) {
    Model m = train_one(input, styles, off, progress);
    m.diagnostics.short_clips = any_short ? "whole clips (auto: a window of " + std::to_string(settings.window) +
                                                " frames is not longer than the crops of " +
                                                std::to_string(Settings::kAutoShortCropFrames) + ")"
                                          : "no training clip is shorter than a window";
    return m;
  }
  Settings on = settings;
  on.short_crop = Settings::kAutoShortCropFrames;
  const std::string crops = "crops of " + std::to_string(on.short_crop) + " frames";
  say(progress, "clips shorter than a window: training with " + crops + " and with whole clips");
  // A candidate that cannot be trained (e.g. no out-of-fold clip named
  // right) leaves the other; both failing reports the whole-clip error.
  Model whole, cropped;
  bool whole_ok = true, cropped_ok = true;
  try {
    cropped = train_one(input, styles, on, progress);
  } catch (const Error& e) {
    cropped_ok = false;
    say(progress, std::string("crops: ") + e.what());
  }
  try {
    whole = train_one(input, styles, off, progress);
  } catch (const Error& e) {
    if (!cropped_ok) throw;
    say(progress, std::string("whole clips: ") + e.what());
    whole_ok = false;
  }
  if (!whole_ok || !cropped_ok) {
    Model& only = whole_ok ? whole : cropped;
    only.diagnostics.short_clips = whole_ok ? "whole clips (auto: crops could not be trained)"
                                            : crops + " (auto: whole clips could not be trained)";
    say(progress, "kept " + only.diagnostics.short_clips);
    return std::move(only);
  }
  const TrainingDiagnostics& c = cropped.diagnostics;
  const TrainingDiagnostics& w = whole.diagnostics;
  const bool crop = c.oof_correct != w.oof_correct ? c.oof_correct > w.oof_correct : c.oof_ratio < w.oof_ratio;
  Model& kept = crop ? cropped : whole;
  kept.diagnostics.short_clips =
      crop ? crops + " (auto: " + out_of_fold_summary(cropped) + ", whole clips " + out_of_fold_summary(whole) + ")"
           : "whole clips (auto: " + out_of_fold_summary(whole) + ", " + crops + " " + out_of_fold_summary(cropped) +
                 ")";
  say(progress, "kept " + kept.diagnostics.short_clips);
  return std::move(kept);
}

}  // namespace

Model train(const std::vector<TrainingClip>& input, const std::vector<std::string>& styles, const Settings& settings,
            const Progress& progress) {
  settings.validate();
  Model model;
  if (settings.short_crop == Settings::kAutoShortCrop) {
    model = train_choosing_short_crop(input, styles, settings, progress);
  } else {
    model = train_one(input, styles, settings, progress);
    model.diagnostics.short_clips = settings.short_crop > 0
                                        ? "crops of " + std::to_string(settings.short_crop) + " frames (asked)"
                                        : "whole clips (asked)";
  }
  for (const TrainingClip& tc : input)  // the skeleton other rigs are retargeted onto
    if (std::find(styles.begin(), styles.end(), tc.style) != styles.end() && tc.clip.skeleton() &&
        tc.clip.skeleton()->convention() == Convention::acclaim) {
      model.skeleton = tc.clip.skeleton();
      break;
    }
  return model;
}

}  // namespace motiongen::discriminator
