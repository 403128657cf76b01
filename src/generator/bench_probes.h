// Entry points for bench/generator_bench (torch stays inside the library):
// the generator's network with random weights on random data.
#pragma once

#include <memory>

#include "generator/fast_gru.h"
#include "motiongen/generator/generator.h"

namespace motiongen::generator {

// A training step (forward, backward, Adam) of a random batch of `batch` x
// `frames` x `features` with a one-step loss, on `settings.threads` torch threads.
class TrainingStepProbe {
 public:
  TrainingStepProbe(const Settings& settings, int features, int batch, int frames);
  ~TrainingStepProbe();
  void step();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Batch-1 generation on the libtorch module: one GRU step per frame, the
// output fed back and the state carried.
class LibtorchStepProbe {
 public:
  LibtorchStepProbe(const Settings& settings, int features);
  ~LibtorchStepProbe();
  void step();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The hand-written batch-1 copy of a randomly initialised module.
FastNet random_fast_net(const Settings& settings, int features);

}  // namespace motiongen::generator
