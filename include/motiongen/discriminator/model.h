// A trained discriminator: what recognition reads (saved), how it was trained
// (saved, never read by recognition), and the runtime packing (not saved).
#pragma once

#include <string>
#include <vector>

#include "motiongen/discriminator/packed_templates.h"
#include "motiongen/discriminator/settings.h"
#include "motiongen/features/features.h"
#include "motiongen/mocap/clip.h"

namespace motiongen::discriminator {

// What train() found on the way (Alg. 2's table, the calibration folds, the
// short-clip choice); reports and `discriminator show` print it.
struct TrainingDiagnostics {
  std::vector<double> channel_accuracy;      // Alg. 2, R per channel (training windows)
  std::vector<double> channel_accuracy_oof;  // the same on held-out windows (crucial_by out_of_fold; else empty)
  std::string crucial_rule;                  // "threshold" or how the fallback chose
  std::string calibration;                   // how the out-of-fold data was split
  int oof_clips = 0;                         // out-of-fold clips scored for the calibrated rule
  int oof_correct = 0;                       // of which the nearest style was right
  double oof_ratio = 0;                      // their mean distance to the own style over the nearest other style's
  std::string short_clips;                   // how clips shorter than a window were handled (and why)
  int training_clips = 0;
  int training_windows = 0;
};

struct Model {
  Settings settings;
  double fps = 120;
  std::vector<std::string> styles;
  std::vector<std::string> channels;  // feature channel names
  features::Normalizer normalizer;
  std::vector<std::vector<float>> templates;  // [set * channels + channel], each its own length
  std::vector<int> template_style;            // style of each template set
  std::vector<std::string> crucial_joints;
  std::vector<int> crucial_channels;
  double novelty_limit = 0;            // calibrated: largest accepted novelty score (finite, > 0)
  bool legacy_rule = false;            // a version-1 file: agreement + per-style distance limits
  double agreement_threshold = 0;      // version-1 files only: fraction of crucial DOF votes
  std::vector<double> distance_limit;  // version-1 files only: per style
  TrainingDiagnostics diagnostics;
  // The skeleton of the first training clip (an ASF), which clips of other
  // rigs are retargeted onto; null for files written before it was saved.
  std::shared_ptr<const Skeleton> skeleton;
  // The crucial channels' templates interleaved for the DTW kernel; not
  // saved: pack_templates() rebuilds it (train() and load() call it).
  // recognize() uses it on one thread (and packs on the fly when it is out
  // of date).
  PackedTemplates packed;

  int sets() const { return static_cast<int>(template_style.size()); }
  const std::vector<float>& template_of(int set, int channel) const {
    return templates[static_cast<std::size_t>(set) * channels.size() + static_cast<std::size_t>(channel)];
  }
  // The first template set of a style (-1 if none).
  int first_set(int style) const;
  double paper_threshold_per_window() const { return 9.0 / 5.0 * static_cast<double>(crucial_joints.size()); }
  // (9/5) h votes can only be reached when there are that many crucial DOF.
  bool paper_rule_can_accept() const {
    return paper_threshold_per_window() <= static_cast<double>(crucial_channels.size()) + 1e-9;
  }
};

// The model voting only on the crucial DOF of bones a clip can show: the
// crucial channels of the `hidden` bones (e.g. those a rig's map leaves out)
// leave the vote, and so do the hidden crucial joints; templates, distances
// and the calibrated rule's limit are kept (its distances are means per
// crucial DOF, so they stay comparable). Throws Error naming the hidden
// bones when no crucial DOF is left. `hidden_if_any_left` (e.g. bones that
// do not move in the clip) leave the vote too, unless that would leave no
// crucial DOF.
Model without_bones(const Model& model, const std::vector<std::string>& hidden,
                    const std::vector<std::string>& hidden_if_any_left = {});

// Feature clip of a raw clip as the model sees it (normalised); resampled to
// the model's rate when it differs.
Clip model_features(const Model& model, const Clip& clip);

}  // namespace motiongen::discriminator
