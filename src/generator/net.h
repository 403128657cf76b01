// The generator's torch module: GRU layers (dropout between them), dropout on
// the last GRU output, a dense layer; residual: plus the input's last frame;
// ReLU on the output when configured. Internal: the only header with torch.
#pragma once

#include <torch/torch.h>

#include <utility>

#include "generator/fast_gru.h"
#include "motiongen/generator/generator.h"

namespace motiongen::generator {

struct NetImpl : torch::nn::Module {
  NetImpl(int features, const Settings& s);
  // x: [B, T, F]; h: [L, B, H] or undefined. Returns the next frame [B, F] and the state.
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& x, const torch::Tensor& h);
  bool residual, relu;
  torch::nn::GRU gru{nullptr};
  torch::nn::Dropout drop{nullptr};
  torch::nn::Linear dense{nullptr};
};
TORCH_MODULE(Net);

// The batch-1 inference copy of a module's weights (eval mode: no dropout).
FastNet fast_net(Net& net, const Settings& s);

}  // namespace motiongen::generator
