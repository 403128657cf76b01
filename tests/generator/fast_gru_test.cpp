#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "motiongen/generator/generator.h"

namespace motiongen::generator {
namespace {

// A model of random weights (uniform in +-1/sqrt(H), as torch initialises
// them), all tensors given.
Model random_model(const Settings& s, int features, unsigned seed) {
  std::mt19937 rng(seed);
  const float a = 1.0f / std::sqrt(static_cast<float>(s.hidden));
  std::uniform_real_distribution<float> u(-a, a);
  const auto tensor = [&](std::size_t n) {
    std::vector<float> v(n);
    for (float& x : v) x = u(rng);
    return v;
  };
  const std::size_t feature_count = static_cast<std::size_t>(features), hidden = static_cast<std::size_t>(s.hidden);
  std::vector<std::pair<std::string, std::vector<float>>> tensors;
  for (int l = 0; l < s.layers; ++l) {
    const std::string k = std::to_string(l);
    tensors.emplace_back("gru.weight_ih_l" + k, tensor(3 * hidden * (l == 0 ? feature_count : hidden)));
    tensors.emplace_back("gru.weight_hh_l" + k, tensor(3 * hidden * hidden));
    tensors.emplace_back("gru.bias_ih_l" + k, tensor(3 * hidden));
    tensors.emplace_back("gru.bias_hh_l" + k, tensor(3 * hidden));
  }
  tensors.emplace_back("dense.weight", tensor(feature_count * hidden));
  tensors.emplace_back("dense.bias", tensor(feature_count));
  std::vector<std::string> names;
  for (int k = 0; k < features; ++k) names.push_back("f" + std::to_string(k));
  return Model::from_parameters(s, names, tensors);
}

// The hand-written batch-1 step against the libtorch module: the raw next
// frame of a context, and 50 autoregressive steps (state carried, outputs fed
// back, no clamping; the seed-mean shift and ReLU as configured) agree within
// 1e-5 (relative to the value where it exceeds 1).
TEST(GeneratorFastPath, StepEqualsLibtorchForward) {
  struct Case {
    int layers, hidden, features;
    bool paper, mean_shift;
  };
  for (const Case& c : {Case{1, 3, 4, false, true}, Case{2, 5, 7, true, false}, Case{3, 4, 2, false, false},
                        Case{2, 240, 62, false, true}, Case{2, 240, 62, true, false}}) {
    Settings s = c.paper ? Settings::paper() : Settings();
    s.layers = c.layers;
    s.hidden = c.hidden;
    s.window = s.rate_step * 6;
    s.relative_to_seed_mean = c.mean_shift;
    Model m = random_model(s, c.features, static_cast<unsigned>(c.hidden * 10 + c.layers));
    const int frames = 9, steps = 50;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<float> w(static_cast<std::size_t>(frames * c.features));
    for (float& v : w) v = u(rng);
    const std::string what =
        std::to_string(c.layers) + "x" + std::to_string(c.hidden) + (c.paper ? " paper" : " residual");
    m.set_inference(Inference::libtorch);
    const auto want_next = m.next_frame(w, frames);
    const auto want = m.predict_series(w.data(), frames, steps, std::numeric_limits<float>::infinity());
    const auto want_clamped = m.predict_series(w.data(), frames, steps);
    m.set_inference(Inference::fast);
    const auto got_next = m.next_frame(w, frames);
    const auto got = m.predict_series(w.data(), frames, steps, std::numeric_limits<float>::infinity());
    const auto got_clamped = m.predict_series(w.data(), frames, steps);
    ASSERT_EQ(got_next.size(), want_next.size());
    for (std::size_t k = 0; k < got_next.size(); ++k)
      EXPECT_NEAR(got_next[k], want_next[k], 1e-5) << what << " output " << k;
    ASSERT_EQ(got.size(), want.size());
    ASSERT_EQ(got_clamped.size(), want_clamped.size());
    double worst = 0;
    for (std::size_t k = 0; k < got.size(); ++k) {
      const double tol = 1e-5 * std::max(1.0, std::abs(static_cast<double>(want[k])));
      ASSERT_NEAR(got[k], want[k], tol) << what << " step " << k / static_cast<std::size_t>(c.features);
      ASSERT_NEAR(got_clamped[k], want_clamped[k], 1e-5)
          << what << " clamped, step " << k / static_cast<std::size_t>(c.features);
      worst = std::max(worst, std::abs(static_cast<double>(got[k]) - want[k]));
    }
    char diff[32];
    std::snprintf(diff, sizeof diff, "%.3g", worst);
    RecordProperty("max_abs_diff_" + std::to_string(c.layers) + "x" + std::to_string(c.hidden) +
                       (c.paper ? "_paper" : "_residual"),
                   diff);
  }
}

}  // namespace
}  // namespace motiongen::generator
