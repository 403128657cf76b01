// A plain batch-1 inference path for the DCT-domain predictor (Arch::dct,
// eval mode): the observed window relative to its last frame (or, absolute,
// as it is), padded with that frame over the horizon, to DCT coefficients; a spatial dense layer;
// blocks of a temporal dense layer over the coefficients, LayerNorm over the
// features and a residual addition; a spatial dense layer; the inverse DCT of
// the horizon's frames plus the last observed frame. Weights are copied once
// and immutable; one prediction allocates nothing (scratch in a State). No
// torch: net.cpp (fast_dct_net) fills it from the libtorch module, which stays
// the reference.
#pragma once

#include <vector>

namespace motiongen::generator {

class FastDct {
 public:
  FastDct() = default;
  // PyTorch-layout tensors (row-major): fc_in / fc_out weight [F, F], bias
  // [F]; per block, temporal weight [N, N], bias [N], norm weight and bias
  // [F]; N = observed + horizon frames.
  struct BlockWeights {
    const float* temporal_weight;
    const float* temporal_bias;
    const float* norm_weight;
    const float* norm_bias;
  };
  FastDct(int features, int observed, int horizon, const float* fc_in_weight, const float* fc_in_bias,
          const std::vector<BlockWeights>& blocks, const float* fc_out_weight, const float* fc_out_bias,
          bool absolute = false);

  bool empty() const { return features_ == 0; }
  int features() const { return features_; }
  int observed() const { return observed_; }
  int horizon() const { return horizon_; }

  struct State {
    std::vector<float> z, c, t;  // observed x F, N x F, N x F
  };
  State make_state() const;

  // `x`: observed x F frames; `y`: horizon x F predicted frames (not overlapping x).
  void predict(const float* x, State& st, float* y) const;

  static constexpr float kNormEpsilon = 1e-5f;  // torch::nn::LayerNorm's default

 private:
  struct Block {
    std::vector<float> w, b, gamma, beta;
  };
  int features_ = 0, observed_ = 0, horizon_ = 0, n_ = 0;
  std::vector<float> basis_;        // N x N DCT-II (row k: coefficient k)
  std::vector<float> row_sums_;     // absolute inputs: D 1 (the padded window's constant part); empty: relative
  std::vector<float> in_t_, in_b_;  // F x F transposed: in_t_[i * F + o] = weight[o][i]
  std::vector<Block> blocks_;
  std::vector<float> out_t_, out_b_;
};

}  // namespace motiongen::generator
