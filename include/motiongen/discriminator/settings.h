// Settings of a discriminator: window cutting, DTW band, template method,
// crucial-joint selection, short-clip handling and calibration.
#pragma once

#include <string>

#include "motiongen/dtw/dtw.h"
#include "motiongen/features/features.h"

namespace motiongen::discriminator {

enum class TemplateMethod { paper, dba };
enum class Rule { paper, calibrated };
// What ranks DOF for the crucial joints: Alg. 2's accuracy on the training
// windows themselves (the paper), or on held-out windows against templates
// built without their clip (the calibration folds).
enum class CrucialBy { training, out_of_fold };
std::string method_name(TemplateMethod m);
std::string rule_name(Rule r);
Rule rule_from_name(const std::string& name);  // "paper" | "calibrated"; throws Error
// "auto" (Settings::kAutoShortCrop), "0" or a frame count >= 2; throws Error
// whose message starts with `what` (the name the caller knows the value by).
int parse_short_crop(const std::string& text, const std::string& what = "short crop");

struct Settings {
  int window = 240;     // frames per sample, at the clip's own rate (120 fps: 2 s; the paper's 1 s: 120)
  int stride = 120;     // frames between window starts
  int band_radius = 3;  // Sakoe-Chiba radius (the paper's |t - q| <= 3)
  bool full_band = false;
  TemplateMethod method = TemplateMethod::paper;
  features::Kind features = features::Kind::euler;
  bool center = false;  // subtract each clip's mean pose per channel before normalising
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
  int calibration_folds = 5;  // out-of-fold data for the calibrated rule (folds by clip)
  double target_false_reject = 0.05;
  int threads = 0;        // <= 0: all cores
  void validate() const;  // throws Error
  dtw::Band band() const { return {band_radius, full_band}; }
};

}  // namespace motiongen::discriminator
