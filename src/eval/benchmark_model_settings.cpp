// The benchmark model's recipe on top of a generator preset.
#include "motiongen/eval/benchmark_model_settings.h"

#include "motiongen/eval/cmu_mocap.h"

namespace motiongen::eval {

BenchmarkModelSettings benchmark_model_settings(const generator::Settings& preset) {
  BenchmarkModelSettings settings;
  generator::Settings& s = settings.generator;
  s = preset;
  s.window = kObserved;
  s.rate_step = 1;
  s.root = generator::RootFrame::world;  // the benchmark's own features: no AMC root, no tempo copies
  s.tempo = {1.0};
  if (s.arch == generator::Arch::residual) s.rollout = kPredicted;
  s.layers = 1;
  s.hidden = 256;
  s.dropout = 0.1;
  s.epochs = 200;  // the time budget usually ends training
  s.batch = 32;
  s.lr = 1e-3;
  s.seed = 1;
  s.threads = 1;
  s.max_minutes = 12;
  s.window_stride = 2;
  s.uniform_scale = true;     // one scale for all values: the metric weighs every value in its own units
  s.zero_init_output = true;  // the untrained model is zero-velocity
  if (s.arch == generator::Arch::dct) {
    // Chosen on validation files carved from the train split (eval benchmark
    // cmu-mocap --select, docs/results.md): 12 blocks over the 50 observed
    // frames as they are (absolute inputs), the 25 predicted frames one
    // block, no clamping; 200 epochs end training before the budget does.
    s.window = kObserved;
    s.dct_absolute = true;
    s.rollout = kPredicted;
    s.layers = 12;
    s.dropout = 0;
    s.max_minutes = 60;
    settings.clamp_margin = 0;
  }
  return settings;
}

}  // namespace motiongen::eval
