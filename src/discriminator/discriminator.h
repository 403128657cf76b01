// The paper's discriminator (Section 2): per style and per DOF a mean
// spatial-temporal template (Alg. 1, or DBA), crucial joints chosen by
// per-DOF nearest-template accuracy (Alg. 2), and recognition by votes of the
// crucial DOF with "not in the database" (Alg. 3), plus a calibrated
// acceptance rule for open-set rejection.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dtw/dtw.h"
#include "features/features.h"
#include "mocap/clip.h"

namespace motiongen::discriminator {

enum class TemplateMethod { paper, dba };
enum class Rule { paper, calibrated };
std::string method_name(TemplateMethod m);
std::string rule_name(Rule r);

struct Settings {
  int window = 120;             // frames per sample, at the clip's own rate (120 fps: 1 s)
  int stride = 60;              // frames between window starts
  int band_radius = 3;          // Sakoe-Chiba radius (the paper's |t - q| <= 3)
  bool full_band = false;
  TemplateMethod method = TemplateMethod::paper;
  features::Kind features = features::Kind::euler;
  double crucial_threshold = 0.995;  // Alg. 2 (the paper's 99.5 %)
  int min_crucial_joints = 17;  // fewer joints over the threshold: take this many best-ranked (the paper found 17)
  int dba_iterations = 10;
  int calibration_folds = 5;    // out-of-fold data for the calibrated rule (folds by clip)
  double target_false_reject = 0.05;
  int threads = 0;              // <= 0: all cores
  void validate() const;        // throws Error
  dtw::Band band() const { return {band_radius, full_band}; }
};

struct TrainingClip {
  std::string id;       // trial id; folds never split one
  std::string subject;
  std::string style;
  Clip clip;            // AMC clip (full skeleton layout)
};

struct Model {
  Settings settings;
  double fps = 120;
  std::vector<std::string> styles;
  std::vector<std::string> channels;      // feature channel names
  features::Normalizer normalizer;
  std::vector<std::vector<float>> templates;  // [style * channels + channel], each its own length
  std::vector<double> channel_accuracy;   // Alg. 2, R per channel
  std::vector<std::string> crucial_joints;
  std::vector<int> crucial_channels;
  std::string crucial_rule;               // "threshold" or how the fallback chose
  double agreement_threshold = 0;         // calibrated: fraction of crucial DOF votes
  std::vector<double> distance_limit;     // calibrated: per style
  std::string calibration;                // how the out-of-fold data was split
  int training_clips = 0;
  int training_windows = 0;

  const std::vector<float>& template_of(int style, int channel) const {
    return templates[static_cast<std::size_t>(style) * channels.size() + static_cast<std::size_t>(channel)];
  }
  double paper_threshold_per_window() const { return 9.0 / 5.0 * static_cast<double>(crucial_joints.size()); }
  // (9/5) h votes can only be reached when there are that many crucial DOF.
  bool paper_rule_can_accept() const {
    return paper_threshold_per_window() <= static_cast<double>(crucial_channels.size()) + 1e-9;
  }
};

using Progress = std::function<void(const std::string&)>;

// Trains on clips whose style is in `styles` (others are ignored).
Model train(const std::vector<TrainingClip>& clips, const std::vector<std::string>& styles, const Settings& settings,
            const Progress& progress = {});

struct WindowVotes {
  int start = 0;
  int style = -1;
  std::vector<int> votes;
};

struct Recognition {
  std::vector<int> votes;        // per style, summed over windows
  int best = -1;                 // style with the most votes
  int windows = 0;
  double paper_threshold = 0;    // (9/5) h x windows
  bool accepted_paper = false;
  double agreement = 0;          // votes[best] / (crucial DOF x windows)
  double distance = 0;           // mean per-cell DTW distance to the best style's crucial templates
  int nearest = -1;              // style of the smallest mean crucial-DOF distance (calibrated rule)
  double nearest_distance = 0;
  double nearest_agreement = 0;  // share of crucial-DOF votes for `nearest`
  bool accepted_calibrated = false;
  std::vector<WindowVotes> window_votes;
  bool accepted(Rule r) const { return r == Rule::paper ? accepted_paper : accepted_calibrated; }
  // The style each rule names: Alg. 3's most votes, or the calibrated rule's
  // nearest templates (sum of crucial-DOF distances).
  int style(Rule r) const { return r == Rule::paper ? best : nearest; }
};

// Features of `clip` (AMC, full layout) against the model; resampled to the
// model's rate when it differs.
Recognition recognize(const Model& model, const Clip& clip, int threads = 1);

// Feature clip of a raw clip as the model sees it (normalised).
Clip model_features(const Model& model, const Clip& clip);

// Versioned, checksummed model file. load() throws Error naming the file.
void save(const Model& model, const std::string& path);
Model load(const std::string& path);

// Template building on one DOF (exposed for tests): sequences of any lengths;
// the template takes the time axis of the first sequence of `length` frames
// (or of the longest one).
std::vector<float> build_template(const std::vector<std::vector<float>>& seqs, TemplateMethod method,
                                  const dtw::Band& band, int iterations = 10);

}  // namespace motiongen::discriminator
