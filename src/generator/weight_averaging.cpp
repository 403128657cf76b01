#include "generator/weight_averaging.h"

#include <algorithm>

namespace motiongen::generator {

void WeightAverage::start(Net& net) {
  if (!on()) return;
  for (const auto& p : net->parameters()) tensors.push_back(p.detach().clone());
}

void WeightAverage::update(Net& net) {
  if (!on()) return;
  torch::NoGradGuard ng;
  auto params = net->parameters();
  ++steps;
  const double step_decay = std::min(decay, (1.0 + static_cast<double>(steps)) / (10.0 + static_cast<double>(steps)));
  for (std::size_t i = 0; i < params.size(); ++i)
    tensors[i].mul_(step_decay).add_(params[i].detach(), 1.0 - step_decay);
}

void WeightAverage::swap_in(Net& net) {
  raw.clear();
  if (!on()) return;
  torch::NoGradGuard ng;
  auto params = net->parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    raw.push_back(params[i].detach().clone());
    params[i].copy_(tensors[i]);
  }
}

void WeightAverage::swap_out(Net& net) {
  if (raw.empty()) return;
  torch::NoGradGuard ng;
  auto params = net->parameters();
  for (std::size_t i = 0; i < params.size(); ++i) params[i].copy_(raw[i]);
  raw.clear();
}

}  // namespace motiongen::generator
