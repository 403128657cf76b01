#include "generator/fast_gru.h"

#include <algorithm>
#include <cmath>

#include "generator/fast_kernels.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {

namespace {

float sigmoid(float v) { return 1.0f / (1.0f + std::exp(-v)); }

}  // namespace

FastNet::FastNet(int features, int hidden, const std::vector<LayerWeights>& layers, const float* dense_weight,
                 const float* dense_bias, bool residual, bool relu)
    : features_(features), hidden_(hidden), residual_(residual), relu_(relu) {
  if (features < 1 || hidden < 1 || layers.empty())
    throw Error("FastNet: features, hidden units and layers must be positive");
  const int G = 3 * hidden;
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const LayerWeights& w = layers[l];
    Layer L;
    L.in = l == 0 ? features : hidden;
    L.wih_t = transposed(w.weight_ih, G, L.in);
    L.whh_t = transposed(w.weight_hh, G, hidden);
    L.bih.assign(w.bias_ih, w.bias_ih + G);
    L.bhh.assign(w.bias_hh, w.bias_hh + G);
    layers_.push_back(std::move(L));
  }
  dense_t_ = transposed(dense_weight, features, hidden);
  dense_b_.assign(dense_bias, dense_bias + features);
}

FastNet::State FastNet::make_state() const {
  State st;
  st.h.assign(layers_.size() * static_cast<std::size_t>(hidden_), 0.0f);
  st.gi.assign(3 * static_cast<std::size_t>(hidden_), 0.0f);
  st.gh.assign(3 * static_cast<std::size_t>(hidden_), 0.0f);
  return st;
}

void FastNet::reset(State& st) { std::fill(st.h.begin(), st.h.end(), 0.0f); }

void FastNet::step(const float* x, State& st, float* y) const {
  const int H = hidden_, G = 3 * H;
  float* gi = st.gi.data();
  float* gh = st.gh.data();
  const float* in = x;
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const Layer& L = layers_[l];
    float* h = st.h.data() + l * static_cast<std::size_t>(H);
    affine_t(L.wih_t.data(), L.bih.data(), in, L.in, G, gi);
    affine_t(L.whh_t.data(), L.bhh.data(), h, H, G, gh);
    // torch.nn.GRU: r = s(i_r + h_r), z = s(i_z + h_z), n = tanh(i_n + r h_n),
    // h' = (h - n) z + n (= (1 - z) n + z h, in libtorch's order of operations).
    for (int k = 0; k < H; ++k) {
      const float r = sigmoid(gi[k] + gh[k]);
      const float z = sigmoid(gi[H + k] + gh[H + k]);
      const float n = std::tanh(gi[2 * H + k] + r * gh[2 * H + k]);
      h[k] = (h[k] - n) * z + n;
    }
    in = h;
  }
  if (!y) return;
  affine_t(dense_t_.data(), dense_b_.data(), in, H, features_, y);
  if (residual_)
    for (int k = 0; k < features_; ++k) y[k] = x[k] + y[k];
  if (relu_)
    for (int k = 0; k < features_; ++k) y[k] = std::max(y[k], 0.0f);
}

}  // namespace motiongen::generator
