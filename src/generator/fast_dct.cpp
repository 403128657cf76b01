#include "generator/fast_dct.h"

#include <algorithm>
#include <cmath>

#include "generator/dct.h"
#include "generator/fast_kernels.h"

namespace motiongen::generator {

namespace {

// rows x F: dst[r] = W src[r] + b, with W given transposed (wt: F x F).
void spatial(const float* src, int rows, int f, const std::vector<float>& wt, const std::vector<float>& b, float* dst) {
  const std::size_t fs = static_cast<std::size_t>(f);
  for (int r = 0; r < rows; ++r)
    affine_t(wt.data(), b.data(), src + static_cast<std::size_t>(r) * fs, f, f, dst + static_cast<std::size_t>(r) * fs);
}

}  // namespace

FastDct::FastDct(int features, int observed, int horizon, const float* fc_in_weight, const float* fc_in_bias,
                 const std::vector<BlockWeights>& blocks, const float* fc_out_weight, const float* fc_out_bias,
                 bool absolute)
    : features_(features), observed_(observed), horizon_(horizon), n_(observed + horizon) {
  const std::vector<double> d = dct_matrix(n_);
  basis_.assign(d.begin(), d.end());
  if (absolute) {
    // Summed in float as the libtorch module sums its float basis.
    row_sums_.assign(static_cast<std::size_t>(n_), 0.0f);
    for (std::size_t k = 0; k < row_sums_.size(); ++k)
      for (std::size_t t = 0; t < row_sums_.size(); ++t) row_sums_[k] += basis_[k * row_sums_.size() + t];
  }
  in_t_ = transposed(fc_in_weight, features, features);
  in_b_.assign(fc_in_bias, fc_in_bias + features);
  out_t_ = transposed(fc_out_weight, features, features);
  out_b_.assign(fc_out_bias, fc_out_bias + features);
  const std::size_t nn = static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_);
  for (const BlockWeights& w : blocks)
    blocks_.push_back({std::vector<float>(w.temporal_weight, w.temporal_weight + nn),
                       std::vector<float>(w.temporal_bias, w.temporal_bias + n_),
                       std::vector<float>(w.norm_weight, w.norm_weight + features),
                       std::vector<float>(w.norm_bias, w.norm_bias + features)});
}

FastDct::State FastDct::make_state() const {
  const std::size_t f = static_cast<std::size_t>(features_);
  State st;
  st.z.resize(static_cast<std::size_t>(observed_) * f);
  st.c.resize(static_cast<std::size_t>(n_) * f);
  st.t.resize(static_cast<std::size_t>(n_) * f);
  return st;
}

void FastDct::predict(const float* x, State& st, float* y) const {
  const std::size_t f = static_cast<std::size_t>(features_), n = static_cast<std::size_t>(n_),
                    obs = static_cast<std::size_t>(observed_);
  const float* last = x + (obs - 1) * f;
  for (std::size_t t = 0; t < obs; ++t)
    for (std::size_t k = 0; k < f; ++k) st.z[t * f + k] = x[t * f + k] - last[k];
  // Coefficients of the window relative to its last frame; the padded
  // horizon frames are zero, so only the observed columns of D count.
  std::fill(st.t.begin(), st.t.end(), 0.0f);
  for (std::size_t k = 0; k < n; ++k) {
    float* row = st.t.data() + k * f;
    for (std::size_t t = 0; t < obs; ++t) {
      const float dk = basis_[k * n + t];
      const float* z = st.z.data() + t * f;
      for (std::size_t c = 0; c < f; ++c) row[c] += dk * z[c];
    }
    if (!row_sums_.empty())
      for (std::size_t c = 0; c < f; ++c) row[c] += row_sums_[k] * last[c];
  }
  spatial(st.t.data(), n_, features_, in_t_, in_b_, st.c.data());
  for (const Block& b : blocks_) {
    // Temporal dense layer: t[k] = sum_j W[k][j] c[j] + b[k].
    for (std::size_t k = 0; k < n; ++k) {
      float* row = st.t.data() + k * f;
      std::fill(row, row + f, b.b[k]);
      for (std::size_t j = 0; j < n; ++j) {
        const float w = b.w[k * n + j];
        const float* cj = st.c.data() + j * f;
        for (std::size_t c = 0; c < f; ++c) row[c] += w * cj[c];
      }
      // LayerNorm over the features (biased variance, as torch), then the residual.
      double mean = 0, var = 0;
      for (std::size_t c = 0; c < f; ++c) mean += row[c];
      mean /= static_cast<double>(f);
      for (std::size_t c = 0; c < f; ++c) var += (row[c] - mean) * (row[c] - mean);
      var /= static_cast<double>(f);
      const float inv = static_cast<float>(1.0 / std::sqrt(var + kNormEpsilon)), m = static_cast<float>(mean);
      for (std::size_t c = 0; c < f; ++c) row[c] = (row[c] - m) * inv * b.gamma[c] + b.beta[c];
    }
    for (std::size_t i = 0; i < n * f; ++i) st.c[i] += st.t[i];
  }
  spatial(st.c.data(), n_, features_, out_t_, out_b_, st.t.data());
  // Inverse DCT of the horizon's frames (x = D^T c) plus the last observed frame.
  const std::size_t h = static_cast<std::size_t>(horizon_);
  for (std::size_t r = 0; r < h; ++r) {
    float* out = y + r * f;
    std::copy(last, last + f, out);
    for (std::size_t k = 0; k < n; ++k) {
      const float dk = basis_[k * n + obs + r];
      const float* ck = st.t.data() + k * f;
      for (std::size_t c = 0; c < f; ++c) out[c] += dk * ck[c];
    }
  }
}

}  // namespace motiongen::generator
