// An exponential moving average of the weights (Polyak averaging,
// Settings::ema), which validation, the best epoch and the saved model use
// instead of the last optimiser step's weights. Internal (torch).
#pragma once

#include <vector>

#include "generator/net.h"

namespace motiongen::generator {

struct WeightAverage {
  double decay = 0;                    // Settings::ema; 0: off
  std::vector<torch::Tensor> tensors;  // the average, one per module parameter
  long long steps = 0;                 // optimiser steps averaged so far
  std::vector<torch::Tensor> raw;      // the optimiser's weights while the average is in the module

  bool on() const { return decay > 0; }
  // Starts the average at the module's (initial) weights; nothing when off.
  void start(Net& net);
  // After an optimiser step. The decay warms up as (1 + t) / (10 + t) until it
  // reaches `decay`, so the average does not stay near the initial weights
  // when the best epoch comes early.
  void update(Net& net);
  // Puts the average into the module, keeping its own weights; swap_out puts
  // them back. Nothing when off.
  void swap_in(Net& net);
  void swap_out(Net& net);
};

}  // namespace motiongen::generator
