// The generator's experiments beyond rollout error: one-step
// reconstruction (Table 5, and Table 1's R^2), joint repair against linear and
// cubic interpolation, and the smoothness of style transitions against the
// velocities inside real clips. Only the generator's Model API is used.
#pragma once

#include <string>
#include <vector>

#include "motiongen/generator/generator.h"
#include "motiongen/mocap/dataset.h"

namespace motiongen::eval {

// ---- reconstruction: every frame from the true frames up to `ahead` before it

struct ReconstructionSettings {
  int context = 60;  // true frames before the first predicted one
  int stride = 1;    // predict every `stride`-th frame
  int ahead = 4;     // frames ahead of the true past (4 at 120 fps = 1/30 s, one model step of the residual recipe)
  std::string curve_channel;  // e.g. "rradius.rx": keep predicted/actual curves
  void validate() const;
};

struct ClipReconstruction {
  std::string clip;
  int frames = 0;                        // predicted frames
  double mse = 0;                        // normalised (model's training ranges)
  double rmse_deg = 0;                   // over rotational channels, mean over frames
  double ss_res = 0, ss_tot = 0;         // normalised, for R^2
  std::vector<float> predicted, actual;  // curve_channel, per predicted frame
};

struct ReconstructionReport {
  std::string style;
  std::vector<ClipReconstruction> clips;
  double mse_mean = 0, mse_sd = 0, rmse_mean = 0, rmse_sd = 0;
  double r2 = 0;  // 1 - sum ss_res / sum ss_tot, pooled over clips
};

ReconstructionReport reconstruct(const generator::Model& model, const std::vector<DatasetClip>& clips,
                                 const ReconstructionSettings& settings);
std::string reconstruction_json(const ReconstructionReport& r);

// ---- repair: masked joints, model against interpolation ------------------

struct RepairExperimentSettings {
  std::vector<int> gaps = {10, 30, 60, 120};  // masked frames
  std::vector<int> joints = {1, 2, 3};        // masked bones at once
  int cases = 4;                              // random cases per (gap, joints) and clip
  int context = 60;                           // true frames kept before a gap
  unsigned seed = 1;
  // Bones the cases draw from (those of the skeleton that have DOF).
  std::vector<std::string> bones = {"lfemur",  "rfemur",    "ltibia",    "rtibia", "lhumerus", "rhumerus", "lradius",
                                    "rradius", "lowerback", "upperback", "head",   "lfoot",    "rfoot"};
  void validate() const;
};

struct RepairCell {
  int gap = 0, joints = 0, cases = 0;
  double model = 0, linear = 0, cubic = 0;  // RMSE (degrees) over the masked values
};

struct RepairReport {
  std::string style;
  std::vector<RepairCell> cells;
};

RepairReport repair_experiment(const generator::Model& model, const std::vector<DatasetClip>& clips,
                               const RepairExperimentSettings& settings);
std::string repair_json(const RepairReport& r);

// ---- transitions: seam velocity against real clips ------------------------

// Pose speed of every frame step: the L2 norm over rotational channels of the
// frame-to-frame change (degrees per frame, differences wrapped to +-180).
std::vector<double> pose_speed(const Clip& clip);

struct TransitionSettings {
  std::vector<std::string> styles;  // in order, e.g. walk, run
  int frames = 240;                 // new frames per style
  int seed_frames = 120;            // frames of each seed clip used
  int around = 4;                   // a seam's peak: max speed within +-around frames
  void validate() const;
};

struct TransitionCase {
  std::string seed_clip;
  std::vector<double> seam_peaks;  // one per seam (seed -> style 1, style 1 -> style 2, ...)
  double naive_peak = 0;           // seed followed directly by a real clip of the last style
};

struct TransitionReport {
  std::vector<std::string> styles;
  double real_p99 = 0;  // 99th percentile of pose speed within real clips of the styles
  std::vector<TransitionCase> cases;
  double seams_within = 0;  // fraction of seams with peak <= real_p99
  double naive_within = 0;
};

// `seeds`: clips of the first style to start from; `real`: clips of every
// style (for the percentile and the naive cut's second clip).
TransitionReport transition_experiment(const generator::Bank& bank, const std::vector<DatasetClip>& seeds,
                                       const std::vector<DatasetClip>& real, const TransitionSettings& settings);
std::string transition_json(const TransitionReport& r);

}  // namespace motiongen::eval
