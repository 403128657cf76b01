// MiniRocket (Dempster, Schmidt and Webb, "MINIROCKET: A Very Fast (Almost)
// Deterministic Transform for Time Series Classification", KDD 2021), for
// multivariate series: a fixed set of convolution kernels turns a series of
// any length into a fixed-length feature vector (about 10,000 values), each
// the proportion of positive values (PPV) of one kernel's output minus a
// bias. A linear classifier (ridge.h) on those features does the rest.
//
//  - Kernels: the 84 kernels of length 9 whose weights are -1 except three
//    that are 2 (every choice of 3 positions of 9, in lexicographic order).
//  - Dilations: up to 32 per kernel, spaced exponentially (base 2) from 1 to
//    (length - 1) / 8 of the reference length, rounded down, duplicates
//    merged; each dilation gets features in proportion to how many of the
//    32 rounded to it (features per kernel = features / 84, the remainder
//    spread one each from the smallest dilation up).
//  - Channels: each (dilation, kernel) pair sums its convolution over a
//    random subset of the channels, of floor(2^u) channels, u uniform in
//    [0, log2(min(channels, 9) + 1)).
//  - Biases: for each (dilation, kernel) pair, quantiles of its output on one
//    training example drawn at random; the quantile levels are the
//    low-discrepancy sequence (i * golden ratio) mod 1, i = 1, 2, ...
//  - Padding: the output has the input's length with zeros beyond the ends
//    ("same" convolution); pairs whose (dilation index + kernel index) is odd
//    count PPV only where the kernel lies wholly inside the series (the whole
//    output when the series is too short for that).
//
// Series are channel-major (channels x length, one row per channel) floats.
// A series shorter or longer than the reference length is transformed as it
// is (PPV is a proportion).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace motiongen::recognition {

// A channel-major series: value t of channel c at data[c * length + t].
struct SeriesView {
  const float* data = nullptr;
  int channels = 0;
  int length = 0;
  const float* channel(int c) const { return data + static_cast<std::ptrdiff_t>(c) * length; }
};

constexpr int kMiniRocketKernels = 84;
constexpr int kMiniRocketKernelLength = 9;
// The three positions (0..8) of weight 2 of kernel k (lexicographic order).
const std::array<std::array<int, 3>, kMiniRocketKernels>& minirocket_kernels();

struct MiniRocketSettings {
  int features = 10000;  // rounded down to a multiple of 84 (9,996)
  int max_dilations_per_kernel = 32;
  std::uint32_t seed = 1;  // channel subsets and the examples biases are taken from
  void validate() const;   // throws Error
};

// The fitted transform.
struct MiniRocket {
  int length = 0;    // reference length the dilations were chosen for
  int channels = 0;  // channels of every series it transforms
  std::vector<int> dilations;
  std::vector<int> features_per_dilation;  // per kernel, at each dilation
  // Per (dilation, kernel) pair, dilation-major: the channels summed.
  std::vector<std::vector<int>> channel_subsets;
  std::vector<float> biases;  // one per feature, in feature order
  int pairs() const { return static_cast<int>(dilations.size()) * kMiniRocketKernels; }
  int feature_count() const { return static_cast<int>(biases.size()); }
};

// Dilations and the features each gets, for a reference length (>= 9... any
// length >= 1: lengths below 10 get dilation 1 only).
void minirocket_dilations(int length, const MiniRocketSettings& settings, std::vector<int>& dilations,
                          std::vector<int>& features_per_dilation);
// The first n quantile levels, (i * golden ratio) mod 1 for i = 1..n.
std::vector<double> minirocket_quantiles(int n);

// Dilations and channel subsets (biases left empty).
MiniRocket minirocket_structure(int length, int channels, const MiniRocketSettings& settings);
// Biases of every pair from the training example `example_of_pair[p]`
// (quantile levels in feature order, linear interpolation between order
// statistics, as numpy.quantile does).
void minirocket_fit_biases(MiniRocket& m, const std::vector<SeriesView>& examples,
                           const std::vector<int>& example_of_pair);
// Structure for the longest example's length, examples for the biases drawn
// with the settings' seed. Throws Error when there are no examples or their
// channel counts differ.
MiniRocket fit_minirocket(const std::vector<SeriesView>& examples, const MiniRocketSettings& settings);

// Writes m.feature_count() PPV features of `x` into out. No allocation
// beyond `scratch` (grown once). Throws Error when x's channels differ.
void minirocket_transform(const MiniRocket& m, const SeriesView& x, float* out, std::vector<float>& scratch);

}  // namespace motiongen::recognition
