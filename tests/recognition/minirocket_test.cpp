// MiniRocket against the independent numpy reference (tests/golden/
// make_minirocket_golden.py): dilations, biases and PPV features.
#include "motiongen/recognition/minirocket.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

namespace motiongen::recognition {
namespace {

nlohmann::json golden() {
  std::ifstream in(std::string(MOTIONGEN_SOURCE_DIR) + "/tests/golden/minirocket.json");
  return nlohmann::json::parse(in);
}

// Channel-major floats of a JSON matrix (channels x length).
std::vector<float> values(const nlohmann::json& m) {
  std::vector<float> out;
  for (const auto& row : m)
    for (double v : row) out.push_back(static_cast<float>(v));
  return out;
}

TEST(MiniRocket, KernelsAreTheEightyFourChoicesOfThreePositions) {
  const auto& k = minirocket_kernels();
  EXPECT_EQ(k.front(), (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(k.back(), (std::array<int, 3>{6, 7, 8}));
  for (std::size_t i = 1; i < k.size(); ++i) EXPECT_LT(k[i - 1], k[i]);
}

TEST(MiniRocket, DilationsAndFeatureCountsMatchTheReference) {
  const nlohmann::json g = golden();
  for (const auto& [length, expected] : g["dilations_10000"].items()) {
    std::vector<int> d, per;
    minirocket_dilations(std::stoi(length), MiniRocketSettings{}, d, per);
    EXPECT_EQ(d, expected[0].get<std::vector<int>>()) << "length " << length;
    EXPECT_EQ(per, expected[1].get<std::vector<int>>()) << "length " << length;
    int total = 0;
    for (int f : per) total += f;
    EXPECT_EQ(total * kMiniRocketKernels, 9996);
  }
  const std::vector<double> q = minirocket_quantiles(5);
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_NEAR(q[i], g["quantiles_5"][i].get<double>(), 1e-12);
}

TEST(MiniRocket, BiasesAndFeaturesMatchTheReference) {
  const nlohmann::json g = golden();
  MiniRocketSettings settings;
  settings.features = g["features"];
  const std::vector<float> x = values(g["x"]), shorter = values(g["short"]);
  std::vector<std::vector<float>> ex;
  std::vector<SeriesView> examples;
  for (const auto& e : g["examples"]) ex.push_back(values(e));
  for (std::size_t i = 0; i < ex.size(); ++i)
    examples.push_back({ex[i].data(), 3, static_cast<int>(g["examples"][i][0].size())});
  MiniRocket m = minirocket_structure(static_cast<int>(g["x"][0].size()), 3, settings);
  EXPECT_EQ(m.dilations, g["dilations"].get<std::vector<int>>());
  EXPECT_EQ(m.features_per_dilation, g["features_per_dilation"].get<std::vector<int>>());
  ASSERT_EQ(static_cast<std::size_t>(m.pairs()), g["channel_subsets"].size());
  m.channel_subsets = g["channel_subsets"].get<std::vector<std::vector<int>>>();
  minirocket_fit_biases(m, examples, g["example_of_pair"].get<std::vector<int>>());
  const auto biases = g["biases"].get<std::vector<double>>();
  ASSERT_EQ(static_cast<std::size_t>(m.feature_count()), biases.size());
  for (std::size_t i = 0; i < biases.size(); ++i) EXPECT_NEAR(m.biases[i], biases[i], 1e-5) << "bias " << i;
  std::vector<float> out(biases.size()), scratch;
  for (const auto& [series, key] : {std::pair{&x, "x_features"}, std::pair{&shorter, "short_features"}}) {
    const int length = static_cast<int>(series->size() / 3);
    minirocket_transform(m, {series->data(), 3, length}, out.data(), scratch);
    const auto expected = g[key].get<std::vector<double>>();
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(out[i], expected[i], 1e-6) << key << " feature " << i;
  }
}

TEST(MiniRocket, SameSeedSameTransformAndOtherSeedOtherSubsets) {
  std::vector<float> a(4 * 50), b(4 * 50);
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = static_cast<float>(std::sin(0.1 * static_cast<double>(i)));
    b[i] = static_cast<float>(std::cos(0.07 * static_cast<double>(i)));
  }
  const std::vector<SeriesView> ex{{a.data(), 4, 50}, {b.data(), 4, 50}};
  MiniRocketSettings s;
  const MiniRocket m1 = fit_minirocket(ex, s), m2 = fit_minirocket(ex, s);
  EXPECT_EQ(m1.biases, m2.biases);
  EXPECT_EQ(m1.channel_subsets, m2.channel_subsets);
  EXPECT_EQ(m1.feature_count(), 9996);
  s.seed = 2;
  EXPECT_NE(fit_minirocket(ex, s).channel_subsets, m1.channel_subsets);
  for (const auto& subset : m1.channel_subsets) {
    ASSERT_GE(subset.size(), 1u);
    ASSERT_LE(subset.size(), 4u);
  }
  std::vector<float> f(9996), scratch;
  minirocket_transform(m1, ex[0], f.data(), scratch);
  for (float v : f) ASSERT_TRUE(v >= 0 && v <= 1);
  std::vector<float> wrong(3 * 50);
  EXPECT_THROW(minirocket_transform(m1, {wrong.data(), 3, 50}, f.data(), scratch), std::exception);
}

}  // namespace
}  // namespace motiongen::recognition
