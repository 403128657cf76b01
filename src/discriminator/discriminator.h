// The paper's discriminator (Section 2): per style and per DOF a mean
// spatial-temporal template (Alg. 1, or DBA), crucial joints chosen by
// per-DOF nearest-template accuracy (Alg. 2), and recognition by votes of the
// crucial DOF with "not in the database" (Alg. 3), plus a calibrated
// acceptance rule for open-set rejection.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dtw/dtw.h"
#include "features/features.h"
#include "mocap/clip.h"

namespace motiongen::discriminator {

enum class TemplateMethod { paper, dba };
enum class Rule { paper, calibrated };
// What ranks DOF for the crucial joints: Alg. 2's accuracy on the training
// windows themselves (the paper), or on held-out windows against templates
// built without their clip (the calibration folds).
enum class CrucialBy { training, out_of_fold };
std::string method_name(TemplateMethod m);
// "auto" (Settings::kAutoShortCrop), "0" or a frame count >= 2; throws Error.
int parse_short_crop(const std::string& text);
std::string rule_name(Rule r);

struct Settings {
  int window = 240;             // frames per sample, at the clip's own rate (120 fps: 2 s; the paper's 1 s: 120)
  int stride = 120;             // frames between window starts
  int band_radius = 3;          // Sakoe-Chiba radius (the paper's |t - q| <= 3)
  bool full_band = false;
  TemplateMethod method = TemplateMethod::paper;
  features::Kind features = features::Kind::euler;
  bool center = false;          // subtract each clip's mean pose per channel before normalising
  // Append features::root_motion (the root's horizontal speed and vertical
  // velocity in leg lengths per second) to the rotational features: two more
  // channels of a joint "root_motion", normalised and ranked by Alg. 2 like
  // the others (they vote when that joint is crucial); `center` leaves them
  // alone. Off: the paper's rotational DOF only (files without it).
  bool root_motion = false;
  double crucial_threshold = 0.995;  // Alg. 2 (the paper's 99.5 %)
  CrucialBy crucial_by = CrucialBy::training;
  int min_crucial_joints = 17;  // fewer joints over the threshold: take this many best-ranked (the paper found 17)
  int dba_iterations = 10;
  // Template sets per style: the style's training windows are clustered
  // (k-medoids on the summed per-DOF DTW distance) and every cluster gets its
  // own mean template per DOF (Alg. 1 or DBA over its members). 1 = the
  // paper's one template per style; a style with fewer windows gets fewer.
  // Defaults (2-s windows, 4 sets) are the best measured on CMU (README).
  int templates_per_style = 4;
  // At most this many windows of one style are clustered (evenly spaced, to
  // bound the pairwise DTW cost); every other window joins its nearest medoid.
  int max_clustered_windows = 600;
  // Clips shorter than the window (one sample each; CMU's runs are 128-175
  // frames, about 1.5 gait cycles, starting at any phase). With short_crop
  // > 0 their templates are built from crops of this many frames taken every
  // short_crop_stride frames (so template sets can settle on different
  // phases), and such a clip is compared with every template shorter than it
  // at every shift (steps of band_radius + 1 frames; the smallest per-cell
  // distance counts), at its own tempo instead of stretched along the
  // length-normalised diagonal (with full_band: along the diagonal, no
  // shifts). 0 = off: the whole clip is the template material and is
  // compared along the diagonal (files without the setting). Must be shorter
  // than the window.
  // kAutoShortCrop: train both ways (crops of kAutoShortCropFrames, and off)
  // and keep the model whose out-of-fold clips are named right more often
  // (on a tie: whose out-of-fold clips are nearer their own style relative
  // to the nearest other one) — crops suit cyclic clips (runs), not single actions
  // (HDM05's squats and hops); only when some clip is shorter than a window
  // (at the model's rate) and the window is longer than the crops.
  static constexpr int kAutoShortCrop = -1;
  static constexpr int kAutoShortCropFrames = 96;
  int short_crop = kAutoShortCrop;
  int short_crop_stride = 8;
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

// A model's crucial-channel templates laid out for dtw::lane_distances:
// template sets grouped by template length, and within a group the
// (set, crucial channel) pairs in order set-major, channel-fastest, filling
// the lanes of consecutive blocks (a lane is idle only at a group's end).
// Block b of a group starts at pair b * kBlockLanes, i.e. at crucial channel
// (b * kBlockLanes) % channels: a window's crucial channels repeated along a
// row serve every block as a strided query.
struct PackedTemplates {
  struct Group {
    int length = 0;                 // frames of every template in the group
    std::vector<int> sets;          // template sets, in pair order
    std::vector<dtw::LaneBlock> blocks;
  };
  int sets = 0;                     // the model's set count when packed
  int channels = 0;                 // crucial channels when packed
  // packing_fingerprint() of the model when packed: recognize() repacks when
  // the model's crucial channels or templates changed since.
  std::uint64_t fingerprint = 0;
  std::vector<Group> groups;
  bool empty() const { return groups.empty(); }
};

struct Model {
  Settings settings;
  double fps = 120;
  std::vector<std::string> styles;
  std::vector<std::string> channels;      // feature channel names
  features::Normalizer normalizer;
  std::vector<std::vector<float>> templates;  // [set * channels + channel], each its own length
  std::vector<int> template_style;        // style of each template set
  std::vector<double> channel_accuracy;   // Alg. 2, R per channel (training windows)
  std::vector<double> channel_accuracy_oof;  // the same on held-out windows (crucial_by out_of_fold; else empty)
  std::vector<std::string> crucial_joints;
  std::vector<int> crucial_channels;
  std::string crucial_rule;               // "threshold" or how the fallback chose
  double novelty_limit = 0;               // calibrated: largest accepted novelty score (finite, > 0)
  bool legacy_rule = false;               // a version-1 file: agreement + per-style distance limits
  double agreement_threshold = 0;         // version-1 files only: fraction of crucial DOF votes
  std::vector<double> distance_limit;     // version-1 files only: per style
  std::string calibration;                // how the out-of-fold data was split
  int oof_clips = 0;                      // out-of-fold clips scored for the calibrated rule
  int oof_correct = 0;                    // of which the nearest style was right
  double oof_ratio = 0;                   // their mean distance to the own style over the nearest other style's
  std::string short_clips;                // how clips shorter than a window were handled (and why)
  int training_clips = 0;
  int training_windows = 0;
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

// The calibrated rule's score: mean per-cell distance to the nearest style's
// templates over the share of crucial-DOF votes for it (shares below
// kMinAgreement count as kMinAgreement).
constexpr double kMinAgreement = 0.01;
double novelty(double distance, double agreement);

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
  double novelty = 0;            // nearest_distance / nearest_agreement (calibrated rule)
  std::vector<double> style_distance;  // per style: mean per-cell distance of its nearest template set
  bool accepted_calibrated = false;
  std::vector<WindowVotes> window_votes;
  bool accepted(Rule r) const { return r == Rule::paper ? accepted_paper : accepted_calibrated; }
  // The style each rule names: Alg. 3's most votes, or the calibrated rule's
  // nearest templates (sum of crucial-DOF distances).
  int style(Rule r) const { return r == Rule::paper ? best : nearest; }
};

// The calibrated rule as a vote count, like the paper's threshold: the votes
// the nearest style needs at its distance (version-1 models: the agreement
// share times the crucial DOF and windows).
double calibrated_vote_threshold(const Model& model, const Recognition& r);

// Model::packed for the model's templates and crucial channels (empty when
// a set's crucial templates differ in length, which train() never makes).
PackedTemplates packed_templates(const Model& model);
// A hash of what the packing depends on — the crucial channels, each set's
// style, and every crucial template's length, first, middle and last value —
// cheap enough to check on every recognition (not a hash of every value).
std::uint64_t packing_fingerprint(const Model& model);
void pack_templates(Model& model);

// Features of `clip` (AMC, full layout) against the model; resampled to the
// model's rate when it differs.
Recognition recognize(const Model& model, const Clip& clip, int threads = 1);

// Feature clip of a raw clip as the model sees it (normalised).
Clip model_features(const Model& model, const Clip& clip);

// Versioned, checksummed model file. load() throws Error naming the file.
void save(const Model& model, const std::string& path);
Model load(const std::string& path);

// Template building on one DOF (exposed for tests): sequences of any lengths;
// the template takes the time axis of seqs[reference] (reference < 0: the
// longest sequence).
std::vector<float> build_template(const std::vector<std::vector<float>>& seqs, TemplateMethod method,
                                  const dtw::Band& band, int iterations = 10, int reference = -1);

// k-medoids on a symmetric n x n distance matrix (row-major): cluster index
// of every item (0..k-1, clusters numbered by their medoid's position) and
// the medoids. Deterministic: PAM's greedy BUILD (the overall medoid, then
// the item that lowers the total distance most), then alternating assignment
// and medoid update (not PAM's swap phase).
struct Clustering {
  std::vector<int> cluster;
  std::vector<int> medoids;
};
Clustering k_medoids(const std::vector<double>& dist, int n, int k, int max_iterations = 50);

}  // namespace motiongen::discriminator
