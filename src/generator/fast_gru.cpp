#include "generator/fast_gru.h"

#include <algorithm>
#include <cmath>

#include "motiongen/mocap/error.h"

namespace motiongen::generator {

namespace {

// out[0, m) = b + sum over j of x[j] * wt[j m, j m + m), summed in order of j
// for every output (so the result does not depend on how the compiler
// vectorises the loop over outputs: contiguous rows of wt, no reduction).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
void affine_t(const float* __restrict wt, const float* __restrict b, const float* __restrict x, int n, int m,
              float* __restrict out) {
  std::copy(b, b + m, out);
  const std::ptrdiff_t mm = m;
  int j = 0;
  for (; j + 4 <= n; j += 4) {
    const float x0 = x[j], x1 = x[j + 1], x2 = x[j + 2], x3 = x[j + 3];
    const float* __restrict w0 = wt + j * mm;
    const float* __restrict w1 = w0 + mm;
    const float* __restrict w2 = w1 + mm;
    const float* __restrict w3 = w2 + mm;
    for (int i = 0; i < m; ++i) out[i] = (((out[i] + w0[i] * x0) + w1[i] * x1) + w2[i] * x2) + w3[i] * x3;
  }
  for (; j < n; ++j) {
    const float xj = x[j];
    const float* __restrict w = wt + j * mm;
    for (int i = 0; i < m; ++i) out[i] += w[i] * xj;
  }
}

// [rows, cols] row-major -> [cols, rows] row-major.
std::vector<float> transposed(const float* a, int rows, int cols) {
  std::vector<float> t(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      t[static_cast<std::size_t>(c) * static_cast<std::size_t>(rows) + static_cast<std::size_t>(r)] =
          a[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c)];
  return t;
}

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
