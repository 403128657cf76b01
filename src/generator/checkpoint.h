// A training checkpoint: everything an uninterrupted run holds in memory after
// an epoch, so that a resumed run ends with the same weights. Internal (torch).
#pragma once

#include <limits>
#include <random>
#include <string>
#include <vector>

#include "generator/net.h"
#include "generator/weight_averaging.h"
#include "motiongen/generator/generator.h"

namespace motiongen::generator {

// The training loop's state; a checkpoint file holds it together with the
// module's and the optimiser's state and torch's default random generator.
struct Checkpoint {
  std::string style;
  int windows = 0;  // training windows: another count means other clips or settings
  int epoch = 0;    // epochs done
  double best_loss = std::numeric_limits<double>::infinity();
  int best_epoch = 0;
  std::vector<EpochReport> epochs;
  std::mt19937 rng;                 // the validation split's and every epoch's shuffle
  std::vector<int> order;           // the training windows in the last shuffle's order
  std::vector<torch::Tensor> best;  // the best epoch's weights
  WeightAverage average;
};

// Written atomically.
void write_checkpoint(const std::string& path, const Checkpoint& state, Net& net, torch::optim::Adam& optimizer);
// Reads `path` into `state`, `net` and `optimizer` and sets torch's default
// generator; `state` comes in with the run's style, window count, order and
// average decay, which the file must match (throws Error otherwise).
void read_checkpoint(const std::string& path, Checkpoint& state, Net& net, torch::optim::Adam& optimizer);
// The same on a checkpoint file's bytes already in memory (`path` names it in errors).
void read_checkpoint_bytes(const std::string& bytes, const std::string& path, Checkpoint& state, Net& net,
                           torch::optim::Adam& optimizer);

}  // namespace motiongen::generator
