// MiniRocket's transform: dilations, channel subsets, biases and PPV features.
#include "motiongen/recognition/minirocket.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "motiongen/mocap/error.h"

namespace motiongen::recognition {

const std::array<std::array<int, 3>, kMiniRocketKernels>& minirocket_kernels() {
  static const auto kernels = [] {
    std::array<std::array<int, 3>, kMiniRocketKernels> k{};
    int n = 0;
    for (int a = 0; a < 9; ++a)
      for (int b = a + 1; b < 9; ++b)
        for (int c = b + 1; c < 9; ++c) k[static_cast<std::size_t>(n++)] = {a, b, c};
    return k;
  }();
  return kernels;
}

void MiniRocketSettings::validate() const {
  if (features < kMiniRocketKernels)
    throw Error("MiniRocket needs at least " + std::to_string(kMiniRocketKernels) + " features, not " +
                std::to_string(features));
  if (max_dilations_per_kernel < 1) throw Error("MiniRocket needs at least one dilation per kernel");
}

void minirocket_dilations(int length, const MiniRocketSettings& settings, std::vector<int>& dilations,
                          std::vector<int>& features_per_dilation) {
  settings.validate();
  const int per_kernel = settings.features / kMiniRocketKernels;
  const int max_dilations = std::min(per_kernel, settings.max_dilations_per_kernel);
  const double multiplier = static_cast<double>(per_kernel) / max_dilations;
  const double max_exponent =
      std::max(0.0, std::log2(static_cast<double>(std::max(length, 1) - 1) / (kMiniRocketKernelLength - 1)));
  dilations.clear();
  std::vector<int> counts;
  for (int i = 0; i < max_dilations; ++i) {
    const double e = max_dilations == 1 ? 0.0 : max_exponent * i / (max_dilations - 1);
    const int d = std::max(1, static_cast<int>(std::pow(2.0, e)));
    if (!dilations.empty() && dilations.back() == d)
      ++counts.back();
    else {
      dilations.push_back(d);
      counts.push_back(1);
    }
  }
  features_per_dilation.clear();
  int total = 0;
  for (int c : counts) {
    features_per_dilation.push_back(static_cast<int>(c * multiplier));
    total += features_per_dilation.back();
  }
  for (std::size_t i = 0; total < per_kernel; i = (i + 1) % features_per_dilation.size(), ++total)
    ++features_per_dilation[i];
}

std::vector<double> minirocket_quantiles(int n) {
  const double phi = (std::sqrt(5.0) + 1.0) / 2.0;
  std::vector<double> q(static_cast<std::size_t>(std::max(n, 0)));
  for (int i = 0; i < n; ++i) q[static_cast<std::size_t>(i)] = std::fmod((i + 1) * phi, 1.0);
  return q;
}

MiniRocket minirocket_structure(int length, int channels, const MiniRocketSettings& settings) {
  if (channels < 1) throw Error("MiniRocket needs a series with at least one channel");
  MiniRocket m;
  m.length = length;
  m.channels = channels;
  minirocket_dilations(length, settings, m.dilations, m.features_per_dilation);
  std::mt19937 rng(settings.seed);
  const double max_exponent = std::log2(std::min(channels, 9) + 1.0);
  std::uniform_real_distribution<double> u(0.0, max_exponent);
  std::vector<int> all(static_cast<std::size_t>(channels));
  for (int p = 0; p < m.pairs(); ++p) {
    const int n = std::clamp(static_cast<int>(std::pow(2.0, u(rng))), 1, std::min(channels, 9));
    std::iota(all.begin(), all.end(), 0);
    // Partial Fisher-Yates: the first n of a random permutation.
    for (int i = 0; i < n; ++i) {
      std::uniform_int_distribution<int> pick(i, channels - 1);
      std::swap(all[static_cast<std::size_t>(i)], all[static_cast<std::size_t>(pick(rng))]);
    }
    std::vector<int> subset(all.begin(), all.begin() + n);
    std::sort(subset.begin(), subset.end());
    m.channel_subsets.push_back(std::move(subset));
  }
  return m;
}

namespace {

// Output of one (dilation, kernel, channel subset) over the whole series
// ("same" length, zeros beyond the ends) into c; sum is scratch of x.length.
void convolve(const SeriesView& x, int dilation, const std::array<int, 3>& kernel, const std::vector<int>& subset,
              float* sum, float* c) {
  const int n = x.length;
  std::fill(sum, sum + n, 0.0f);
  for (int ch : subset) {
    const float* v = x.channel(ch);
    for (int t = 0; t < n; ++t) sum[t] += v[t];
  }
  // C = -1 * (all nine taps) + 3 * (the three taps of weight 2).
  std::fill(c, c + n, 0.0f);
  for (int j = 0; j < kMiniRocketKernelLength; ++j) {
    const int shift = (j - kMiniRocketKernelLength / 2) * dilation;
    const bool heavy = j == kernel[0] || j == kernel[1] || j == kernel[2];
    const float w = heavy ? 2.0f : -1.0f;
    const int lo = std::max(0, -shift), hi = std::min(n, n - shift);
    for (int t = lo; t < hi; ++t) c[t] += w * sum[t + shift];
  }
}

// The range PPV counts for pair (dilation index i, kernel k).
std::pair<int, int> ppv_range(int length, int dilation_index, int kernel, int dilation) {
  if ((dilation_index + kernel) % 2 == 0) return {0, length};
  const int pad = (kMiniRocketKernelLength / 2) * dilation;
  if (length - 2 * pad < 1) return {0, length};
  return {pad, length - pad};
}

}  // namespace

void minirocket_fit_biases(MiniRocket& m, const std::vector<SeriesView>& examples,
                           const std::vector<int>& example_of_pair) {
  if (static_cast<int>(example_of_pair.size()) != m.pairs())
    throw Error("MiniRocket biases need one example per (dilation, kernel) pair");
  int total = 0;
  for (int f : m.features_per_dilation) total += f * kMiniRocketKernels;
  const std::vector<double> q = minirocket_quantiles(total);
  m.biases.assign(static_cast<std::size_t>(total), 0.0f);
  const auto& kernels = minirocket_kernels();
  std::vector<float> sum, c, sorted;
  int feature = 0, pair = 0;
  for (std::size_t di = 0; di < m.dilations.size(); ++di)
    for (int k = 0; k < kMiniRocketKernels; ++k, ++pair) {
      const int e = example_of_pair[static_cast<std::size_t>(pair)];
      if (e < 0 || e >= static_cast<int>(examples.size())) throw Error("MiniRocket bias example out of range");
      const SeriesView& x = examples[static_cast<std::size_t>(e)];
      if (x.channels != m.channels || x.length < 1) throw Error("MiniRocket examples must share their channels");
      sum.resize(static_cast<std::size_t>(x.length));
      c.resize(static_cast<std::size_t>(x.length));
      convolve(x, m.dilations[di], kernels[static_cast<std::size_t>(k)],
               m.channel_subsets[static_cast<std::size_t>(pair)], sum.data(), c.data());
      sorted.assign(c.begin(), c.end());
      std::sort(sorted.begin(), sorted.end());
      for (int f = 0; f < m.features_per_dilation[di]; ++f, ++feature) {
        const double pos = q[static_cast<std::size_t>(feature)] * static_cast<double>(sorted.size() - 1);
        const auto lo = static_cast<std::size_t>(pos);
        const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
        const double frac = pos - static_cast<double>(lo);
        m.biases[static_cast<std::size_t>(feature)] =
            static_cast<float>(sorted[lo] + frac * (static_cast<double>(sorted[hi]) - sorted[lo]));
      }
    }
}

MiniRocket fit_minirocket(const std::vector<SeriesView>& examples, const MiniRocketSettings& settings) {
  if (examples.empty()) throw Error("MiniRocket needs at least one training example");
  int length = 0;
  for (const SeriesView& x : examples) {
    if (x.channels != examples[0].channels) throw Error("MiniRocket examples must share their channels");
    length = std::max(length, x.length);
  }
  MiniRocket m = minirocket_structure(length, examples[0].channels, settings);
  std::mt19937 rng(settings.seed ^ 0x9e3779b9u);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(examples.size()) - 1);
  std::vector<int> example_of_pair(static_cast<std::size_t>(m.pairs()));
  for (int& e : example_of_pair) e = pick(rng);
  minirocket_fit_biases(m, examples, example_of_pair);
  return m;
}

void minirocket_transform(const MiniRocket& m, const SeriesView& x, float* out, std::vector<float>& scratch) {
  if (x.channels != m.channels)
    throw Error("MiniRocket was fitted on " + std::to_string(m.channels) + " channels, not " +
                std::to_string(x.channels));
  const auto n = static_cast<std::size_t>(std::max(x.length, 1));
  if (scratch.size() < 2 * n) scratch.resize(2 * n);
  float* sum = scratch.data();
  float* c = scratch.data() + n;
  if (x.length < 1) {
    std::fill(out, out + m.feature_count(), 0.0f);
    return;
  }
  const auto& kernels = minirocket_kernels();
  int feature = 0, pair = 0;
  for (std::size_t di = 0; di < m.dilations.size(); ++di) {
    const int d = m.dilations[di];
    for (int k = 0; k < kMiniRocketKernels; ++k, ++pair) {
      convolve(x, d, kernels[static_cast<std::size_t>(k)], m.channel_subsets[static_cast<std::size_t>(pair)], sum, c);
      const auto [lo, hi] = ppv_range(x.length, static_cast<int>(di), k, d);
      const float inv = 1.0f / static_cast<float>(hi - lo);
      for (int f = 0; f < m.features_per_dilation[di]; ++f, ++feature) {
        const float b = m.biases[static_cast<std::size_t>(feature)];
        int count = 0;
        for (int t = lo; t < hi; ++t) count += c[t] > b ? 1 : 0;
        out[feature] = static_cast<float>(count) * inv;
      }
    }
  }
}

}  // namespace motiongen::recognition
