// The CMU-Mocap benchmark model's recipe: a generator preset adapted to the
// benchmark's own features (expmap rows at 25 fps, 50 observed frames, 25
// predicted). Torch-free, so that the CLI shows these defaults without
// loading torch; generator_benchmark.h trains and scores such a model.
#pragma once

#include "motiongen/generator/generator.h"

namespace motiongen::eval {

struct BenchmarkModelSettings {
  generator::Settings generator;
  bool velocity_inputs = true;  // the per-frame changes of the values as extra model features
  int max_train_files = 0;      // only the first N train files of each action (0: all)
  // Predictions are clamped to the training range widened by this much
  // (normalised units); infinity: no clamping.
  double clamp_margin = 0.25;
};

// `preset` (generator::Settings::preset(...)) with the benchmark's window,
// rate, root and tempo, its rollout (residual: the 25 predicted frames), and
// the benchmark model's size and training budget.
BenchmarkModelSettings benchmark_model_settings(const generator::Settings& preset);

}  // namespace motiongen::eval
