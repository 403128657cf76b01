// The generator's torch module, one of two kinds by Settings::arch.
//  - paper / residual: GRU layers (dropout between them), dropout on the last
//    GRU output, a dense layer; residual: plus the input's last frame; ReLU on
//    the output when configured. forward() gives the next frame.
//  - dct: the DCT-domain predictor (see FastDct): forward_block() maps the
//    observed window [B, T, F] to the next `rollout` frames [B, H, F] at once.
// Internal: the only header with torch.
#pragma once

#include <torch/torch.h>

#include <utility>

#include "generator/fast_dct.h"
#include "generator/fast_gru.h"
#include "motiongen/generator/generator.h"

namespace motiongen::generator {

// One block of the DCT predictor: a dense layer over the N coefficients of
// each feature, LayerNorm over the features, dropout; added to its input.
struct DctBlockImpl : torch::nn::Module {
  DctBlockImpl(int features, int coefficients, double dropout);
  torch::Tensor forward(const torch::Tensor& c);  // [B, N, F] -> [B, N, F]
  torch::nn::Linear temporal{nullptr};
  torch::nn::LayerNorm norm{nullptr};
  torch::nn::Dropout drop{nullptr};
};
TORCH_MODULE(DctBlock);

struct NetImpl : torch::nn::Module {
  NetImpl(int features, const Settings& s);
  // GRU kinds. x: [B, T, F]; h: [L, B, H] or undefined. Returns the next frame [B, F] and the state.
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& x, const torch::Tensor& h);
  // Arch::dct. x: [B, observed, F] -> [B, horizon, F].
  torch::Tensor forward_block(const torch::Tensor& x);
  bool dct = false, residual = false, relu = false;
  bool absolute = false;  // Arch::dct: Settings::dct_absolute
  int observed = 0, horizon = 0;
  torch::nn::GRU gru{nullptr};
  torch::nn::Dropout drop{nullptr};
  torch::nn::Linear dense{nullptr};
  // Arch::dct
  torch::nn::Linear fc_in{nullptr}, fc_out{nullptr};
  torch::nn::ModuleList blocks{nullptr};
  torch::Tensor basis;           // [N, N] DCT-II (a buffer, not a parameter)
  torch::Tensor basis_row_sums;  // [1, N, 1] D 1, for absolute inputs (derived from basis, not saved)
};
TORCH_MODULE(Net);

// The batch-1 inference copy of a module's weights (eval mode: no dropout).
FastNet fast_net(Net& net, const Settings& s);
FastDct fast_dct_net(Net& net, const Settings& s);

// Arch::dct zero-initialised output layer (the untrained model is zero-velocity);
// for the GRU kinds the dense layer.
void zero_output_layer(Net& net);

}  // namespace motiongen::generator
