// The generator evaluation: autoregressive rollout error after 1..h frames,
// next to four baselines computed in the same run on the same clips.
#pragma once

#include <string>
#include <vector>

#include "motiongen/generator/generator.h"
#include "motiongen/mocap/dataset.h"

namespace motiongen::eval {

struct GeneratorEvalSettings {
  int seed_frames = 240;
  std::vector<int> horizons = {100, 200, 400};
  int match_frames = 60;  // nearest neighbour: frames of the seed's end it matches
};

struct MethodErrors {
  std::string name;
  std::vector<double> mse;  // per horizon: mean over clips of the mean over frames 1..h
  std::vector<double> rmse_deg;
};

struct ClipErrors {
  std::string clip;
  // Foot skating (mocap/foot_skating.h) of the model's frames and of the
  // real ones it continues (NaN where a clip shows no contact).
  double skating_model = 0, skating_real = 0;
  std::vector<int> horizons;             // horizons this clip allows
  std::vector<std::vector<double>> mse;  // [method][horizon]
  std::vector<std::vector<double>> rmse_deg;
};

struct GeneratorReport {
  std::string style;
  std::vector<int> horizons;
  std::vector<int> clips_used;        // per horizon
  std::vector<MethodErrors> methods;  // model, zero_velocity, constant_velocity, seed_mean, nearest_neighbour
  std::vector<std::string> database;  // trials the nearest-neighbour baseline searched (set by the caller)
  std::vector<ClipErrors> clips;
  // Foot skating over the clips where both the generated and the real
  // continuation show contact: mean of the per-clip figures.
  double skating_model = 0, skating_real = 0;
  int skating_clips = 0;
};

// The clips of one style split for evaluate_generator: the test clips are
// those of `trials` (empty: every clip); the nearest-neighbour database is
// `database_trials` when given, else every clip that is not a test clip
// (without `trials`: every clip, and evaluate_generator never matches a clip
// with itself).
struct GeneratorEvalClips {
  std::vector<DatasetClip> test, database;
};
GeneratorEvalClips split_generator_eval_clips(const std::vector<DatasetClip>& clips,
                                              const std::vector<std::string>& trials,
                                              const std::vector<std::string>& database_trials);

// `test` clips are evaluated; `database` clips (of the same style) feed the
// nearest-neighbour baseline, never with the clip being predicted.
GeneratorReport evaluate_generator(const generator::Model& model, const std::vector<DatasetClip>& test,
                                   const std::vector<DatasetClip>& database, const GeneratorEvalSettings& settings);

// Per channel of `clip`: 1 / the model's training range, the weight of that
// channel in the normalised MSE (0: left out; rotations spanning under 1
// degree in training, and channels the model does not have, are left out).
std::vector<double> normalised_scales(const generator::Model& model, const Clip& clip);

std::string generator_report_json(const GeneratorReport& r);

}  // namespace motiongen::eval
