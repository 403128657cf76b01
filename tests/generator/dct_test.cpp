// The DCT-domain predictor (Arch::dct): the basis, its forward against
// PyTorch (tests/golden/dct_tiny.json) on both inference paths, block
// feedback, its model file, and training on a series it can learn.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "generator/dct.h"
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/error.h"

namespace motiongen::generator {
namespace {

TEST(Dct, TheBasisIsOrthonormal) {
  for (int n : {1, 2, 7, 35, 75}) {
    const std::vector<double> d = dct_matrix(n);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        double dot = 0;
        for (int t = 0; t < n; ++t)
          dot += d[static_cast<std::size_t>(a * n + t)] * d[static_cast<std::size_t>(b * n + t)];
        EXPECT_NEAR(dot, a == b ? 1.0 : 0.0, 1e-12) << "n " << n << " rows " << a << ", " << b;
      }
  }
}

TEST(Dct, ARoundTripInFloatIsExactTo1e6) {
  const int n = 35;
  const std::vector<double> dd = dct_matrix(n);
  const std::vector<float> d(dd.begin(), dd.end());
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> x(n), c(n, 0.0f), back(n, 0.0f);
  for (float& v : x) v = u(rng);
  for (int k = 0; k < n; ++k)
    for (int t = 0; t < n; ++t)
      c[static_cast<std::size_t>(k)] += d[static_cast<std::size_t>(k * n + t)] * x[static_cast<std::size_t>(t)];
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < n; ++k)
      back[static_cast<std::size_t>(t)] += d[static_cast<std::size_t>(k * n + t)] * c[static_cast<std::size_t>(k)];
  for (int t = 0; t < n; ++t) EXPECT_NEAR(back[static_cast<std::size_t>(t)], x[static_cast<std::size_t>(t)], 1e-6);
  // A cosine of the basis is one coefficient.
  std::vector<double> cosine(n);
  for (int t = 0; t < n; ++t) cosine[static_cast<std::size_t>(t)] = dd[static_cast<std::size_t>(3 * n + t)];
  for (int k = 0; k < n; ++k) {
    double ck = 0;
    for (int t = 0; t < n; ++t) ck += dd[static_cast<std::size_t>(k * n + t)] * cosine[static_cast<std::size_t>(t)];
    EXPECT_NEAR(ck, k == 3 ? 1.0 : 0.0, 1e-12);
  }
}

Settings dct_settings(int blocks, int observed, int horizon) {
  Settings s = Settings::dct();
  s.layers = blocks;
  s.window = observed;
  s.rate_step = 1;
  s.rollout = horizon;
  return s;
}

std::vector<std::string> feature_names(int n) {
  std::vector<std::string> names;
  for (int k = 0; k < n; ++k) names.push_back("f" + std::to_string(k));
  return names;
}

// `count` series of `frames` x `channels` sines, channel c at `rate` x (c + 1)
// radians per frame, series id shifted by id x `phase` frames.
std::vector<TrainingSeries> sine_series(int count, int frames, int channels, float rate, int phase) {
  std::vector<TrainingSeries> series;
  for (int id = 0; id < count; ++id) {
    std::vector<float> v;
    for (int t = 0; t < frames; ++t)
      for (int c = 0; c < channels; ++c) v.push_back(std::sin(rate * static_cast<float>(t * (c + 1) + id * phase)));
    series.push_back({"s" + std::to_string(id), Clip(nullptr, feature_names(channels), 25.0, v, AngleUnit::radians)});
  }
  return series;
}

TEST(DctGolden, ForwardEqualsPyTorch) {
  std::ifstream in(std::string(MOTIONGEN_SOURCE_DIR) + "/tests/golden/dct_tiny.json");
  ASSERT_TRUE(in);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["cases"].size(), 4u);
  int absolute = 0;
  for (const auto& c : j["cases"]) {
    Settings s = dct_settings(c["blocks"].get<int>(), c["observed"].get<int>(), c["horizon"].get<int>());
    s.dct_absolute = c.value("absolute", false);
    absolute += s.dct_absolute ? 1 : 0;
    std::vector<std::pair<std::string, std::vector<float>>> tensors;
    for (const auto& [name, data] : c["tensors"].items()) tensors.emplace_back(name, data.get<std::vector<float>>());
    Model m = Model::from_parameters(s, feature_names(c["features"].get<int>()), tensors);
    for (const Inference inf : {Inference::fast, Inference::libtorch}) {
      m.set_inference(inf);
      const auto got = m.next_frame(c["input"].get<std::vector<float>>(), c["observed"].get<int>());
      const auto want = c["output"].get<std::vector<float>>();
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t k = 0; k < got.size(); ++k)
        EXPECT_NEAR(got[k], want[k], 1e-5) << "output " << k << (inf == Inference::fast ? " (fast)" : " (libtorch)");
    }
  }
  EXPECT_EQ(absolute, 1);
}

// A model with random weights of every tensor (so no layer is the identity).
Model random_model(const Settings& s, int features, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, 0.2f);
  const int n = s.model_window() + s.rollout;
  std::vector<std::pair<std::string, std::vector<float>>> tensors;
  auto add = [&](const std::string& name, int size) {
    std::vector<float> v(static_cast<std::size_t>(size));
    for (float& x : v) x = g(rng);
    tensors.emplace_back(name, v);
  };
  add("fc_in.weight", features * features);
  add("fc_in.bias", features);
  for (int l = 0; l < s.layers; ++l) {
    const std::string k = "blocks." + std::to_string(l) + ".";
    add(k + "temporal.weight", n * n);
    add(k + "temporal.bias", n);
    add(k + "norm.weight", features);
    add(k + "norm.bias", features);
  }
  add("fc_out.weight", features * features);
  add("fc_out.bias", features);
  return Model::from_parameters(s, feature_names(features), tensors);
}

TEST(DctRollout, BlocksFedBackAgreeOnBothPathsAndContinueTheFirstBlock) {
  const Settings s = dct_settings(2, 6, 4);
  Model m = random_model(s, 3, 11);
  std::vector<float> window(6 * 3);
  for (std::size_t k = 0; k < window.size(); ++k) window[k] = 0.3f + 0.05f * static_cast<float>(k % 7);
  const float inf = std::numeric_limits<float>::infinity();
  m.set_inference(Inference::fast);
  const std::vector<float> fast = m.predict_series(window.data(), 6, 11, inf);
  m.set_inference(Inference::libtorch);
  const std::vector<float> ref = m.predict_series(window.data(), 6, 11, inf);
  ASSERT_EQ(fast.size(), 11u * 3u);
  for (std::size_t k = 0; k < fast.size(); ++k) EXPECT_NEAR(fast[k], ref[k], 1e-5) << k;
  // The first 4 frames are the network's block itself (identity normalisation).
  const std::vector<float> block = m.next_frame(window, 6);
  for (std::size_t k = 0; k < block.size(); ++k) EXPECT_NEAR(fast[k], block[k], 1e-5) << k;
  // A shorter context is front-padded with its first frame.
  std::vector<float> padded;
  for (int frame : {0, 0, 0, 1, 2, 3})
    for (int c = 0; c < 3; ++c) padded.push_back(window[static_cast<std::size_t>(frame * 3 + c)]);
  m.set_inference(Inference::fast);
  const std::vector<float> short_ctx = m.predict_series(window.data(), 4, 4, inf);
  const std::vector<float> full = m.next_frame(padded, 6);
  for (std::size_t k = 0; k < full.size(); ++k) EXPECT_NEAR(short_ctx[k], full[k], 1e-5) << k;
  EXPECT_THROW(m.next_frame(window, 5), Error);
}

// Absolute inputs see the pose itself: a window and the same window shifted
// by a constant predict differently (relative inputs: the same shifted
// prediction), on both inference paths, and the setting survives the file.
TEST(DctAbsolute, InputsSeeThePoseAndTheFileKeepsThem) {
  Settings s = dct_settings(2, 6, 4);
  s.dct_absolute = true;
  Model m = random_model(s, 3, 21);
  Settings r = s;
  r.dct_absolute = false;
  Model rel = random_model(r, 3, 21);  // the same weights
  std::vector<float> window(6 * 3), shifted(6 * 3);
  for (std::size_t k = 0; k < window.size(); ++k) {
    window[k] = 0.2f + 0.07f * static_cast<float>(k % 5);
    shifted[k] = window[k] + 0.5f;
  }
  const float inf = std::numeric_limits<float>::infinity();
  for (const Inference i : {Inference::fast, Inference::libtorch}) {
    m.set_inference(i);
    rel.set_inference(i);
    const std::vector<float> a = m.predict_series(window.data(), 6, 4, inf);
    const std::vector<float> b = m.predict_series(shifted.data(), 6, 4, inf);
    const std::vector<float> ra = rel.predict_series(window.data(), 6, 4, inf);
    const std::vector<float> rb = rel.predict_series(shifted.data(), 6, 4, inf);
    double moved = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_NEAR(rb[k] - ra[k], 0.5f, 1e-5) << k;
      moved = std::max(moved, static_cast<double>(std::abs(b[k] - a[k] - 0.5f)));
    }
    EXPECT_GT(moved, 1e-3);
  }
  m.set_inference(Inference::fast);
  const std::vector<float> fast = m.predict_series(window.data(), 6, 9, inf);
  m.set_inference(Inference::libtorch);
  const std::vector<float> ref = m.predict_series(window.data(), 6, 9, inf);
  for (std::size_t k = 0; k < fast.size(); ++k) EXPECT_NEAR(fast[k], ref[k], 1e-5) << k;
  m.set_inference(Inference::fast);  // as a loaded model runs
  const std::string path = (std::filesystem::temp_directory_path() / "motiongen_dct_abs.gen").string();
  m.save(path);
  const Model back = Model::load(path);
  // Version 2 (older readers refuse it instead of predicting as if relative);
  // a relative model stays version 1.
  const auto version = [](const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    unsigned char v[20] = {};
    in.read(reinterpret_cast<char*>(v), 20);
    return static_cast<int>(v[16] | v[17] << 8 | v[18] << 16 | v[19] << 24);
  };
  EXPECT_EQ(version(path), 2);
  rel.save(path);
  EXPECT_EQ(version(path), 1);
  std::filesystem::remove(path);
  EXPECT_TRUE(back.settings().dct_absolute);
  EXPECT_EQ(back.next_frame(window, 6), m.next_frame(window, 6));
}

TEST(DctModelFile, SavesAndLoadsWithIdenticalPredictions) {
  const Settings s = dct_settings(3, 5, 7);
  const Model m = random_model(s, 4, 5);
  const std::string path = (std::filesystem::temp_directory_path() / "motiongen_dct_test.gen").string();
  m.save(path);
  const Model back = Model::load(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.settings().arch, Arch::dct);
  EXPECT_EQ(back.settings().layers, 3);
  std::vector<float> window(5 * 4);
  for (std::size_t k = 0; k < window.size(); ++k) window[k] = std::sin(0.4f * static_cast<float>(k));
  EXPECT_EQ(m.next_frame(window, 5), back.next_frame(window, 5));
}

// Sine waves of several periods: a DCT predictor learns to continue them far
// better than the last frame repeated.
TEST(DctTraining, LearnsSinesBetterThanZeroVelocity) {
  const std::vector<TrainingSeries> series = sine_series(6, 300, 6, 0.05f, 7);
  Settings s = dct_settings(2, 10, 10);
  s.epochs = 40;
  s.threads = 1;
  s.window_stride = 3;
  TrainReport rep;
  const Model m = train_series(series, "sine", s, &rep);
  ASSERT_EQ(rep.epochs.size(), 40u);
  EXPECT_LT(rep.epochs.back().val_loss, rep.epochs.front().val_loss);
  // Held-out phase: model error against zero-velocity on the next 10 frames.
  std::vector<float> window, truth;
  for (int t = 0; t < 20; ++t)
    for (int c = 0; c < 6; ++c)
      (t < 10 ? window : truth).push_back(std::sin(0.05f * static_cast<float>((t + 1000) * (c + 1) + 3)));
  const std::vector<float> pred = m.predict_series(window.data(), 10, 10, std::numeric_limits<float>::infinity());
  double err = 0, zero = 0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    err += std::abs(pred[k] - truth[k]);
    zero += std::abs(window[window.size() - 6 + k % 6] - truth[k]);
  }
  EXPECT_LT(err, 0.5 * zero);
}

// The frame-L2 loss: the untrained (zero-velocity) model's validation loss is
// the mean per-frame error norm, which training lowers; the file keeps it.
TEST(DctTraining, TheFrameL2LossTrainsAndIsStored) {
  const std::vector<TrainingSeries> series = sine_series(5, 200, 4, 0.07f, 5);
  Settings s = dct_settings(2, 8, 6);
  s.loss = Loss::frame_l2;
  s.epochs = 10;
  s.threads = 1;
  TrainReport rep;
  const Model m = train_series(series, "sine", s, &rep);
  EXPECT_LT(rep.epochs.back().val_loss, 0.7 * rep.epochs.front().val_loss);
  const std::string path = (std::filesystem::temp_directory_path() / "motiongen_dct_l2.gen").string();
  m.save(path);
  EXPECT_EQ(Model::load(path).settings().loss, Loss::frame_l2);
  std::filesystem::remove(path);
  EXPECT_EQ(loss_from_name("l2"), Loss::frame_l2);
  EXPECT_EQ(loss_name(Loss::mse), "mse");
  EXPECT_THROW(loss_from_name("l1"), Error);
}

// The velocity term: zero-velocity's loss grows by the weight times the
// squared error of the changes, training lowers it, the file keeps it.
TEST(DctTraining, TheVelocityLossTrainsAndIsStored) {
  const std::vector<TrainingSeries> series = sine_series(5, 200, 4, 0.07f, 5);
  Settings s = dct_settings(2, 8, 6);
  s.epochs = 1;
  s.lr = 1e-12;  // (one epoch that leaves the zero-velocity model as it is)
  s.threads = 1;
  TrainReport plain, with;
  train_series(series, "sine", s, &plain);
  s.velocity_loss = 2.0;
  train_series(series, "sine", s, &with);
  EXPECT_GT(with.epochs.front().val_loss, plain.epochs.front().val_loss * 1.01);
  s.lr = 1e-3;
  s.epochs = 10;
  TrainReport rep;
  const Model m = train_series(series, "sine", s, &rep);
  EXPECT_LT(rep.epochs.back().val_loss, 0.7 * rep.epochs.front().val_loss);
  const std::string path = (std::filesystem::temp_directory_path() / "motiongen_dct_vel.gen").string();
  m.save(path);
  EXPECT_EQ(Model::load(path).settings().velocity_loss, 2.0);
  std::filesystem::remove(path);
  s.velocity_loss = -1;
  EXPECT_THROW(s.validate(), Error);
}

// Short-context training: a model that saw windows cut short and
// front-padded continues a 2-frame seed better than the same recipe trained
// on whole windows only; the file keeps the setting.
TEST(DctTraining, ShortContextTrainingServesShortSeeds) {
  const std::vector<TrainingSeries> series = sine_series(6, 300, 4, 0.06f, 7);
  Settings s = dct_settings(2, 10, 8);
  s.epochs = 30;
  s.threads = 1;
  s.window_stride = 3;
  const Model whole = train_series(series, "sine", s);
  s.short_context = 1.0;
  const Model cut = train_series(series, "sine", s);
  const auto error = [](const Model& m) {
    double e = 0;
    for (int phase : {11, 230, 517}) {
      std::vector<float> seed, truth;
      for (int t = 0; t < 10; ++t)
        for (int c = 0; c < 4; ++c)
          (t < 2 ? seed : truth).push_back(std::sin(0.06f * static_cast<float>((t + phase) * (c + 1))));
      const std::vector<float> pred = m.predict_series(seed.data(), 2, 8, std::numeric_limits<float>::infinity());
      for (std::size_t k = 0; k < truth.size(); ++k) e += std::abs(pred[k] - truth[k]);
    }
    return e;
  };
  EXPECT_LT(error(cut), 0.8 * error(whole));
  const std::string path = (std::filesystem::temp_directory_path() / "motiongen_dct_short.gen").string();
  cut.save(path);
  EXPECT_EQ(Model::load(path).settings().short_context, 1.0);
  std::filesystem::remove(path);
  s.short_context = 1.5;
  EXPECT_THROW(s.validate(), Error);
  // The GRU kinds run a short seed unpadded: neither setting is theirs.
  Settings gru;
  gru.short_context = 0.5;
  EXPECT_THROW(gru.validate(), Error);
  gru.short_context = 0;
  gru.dct_absolute = true;
  EXPECT_THROW(gru.validate(), Error);
}

TEST(DctSettings, AreValidatedAndNamed) {
  EXPECT_EQ(arch_from_name("dct"), Arch::dct);
  EXPECT_EQ(arch_name(Arch::dct), "dct");
  EXPECT_EQ(Settings::preset(preset_from_name("dct")).arch, Arch::dct);
  Settings s = dct_settings(Settings::kMaxBlocks + 1, 10, 10);
  EXPECT_THROW(s.validate(), Error);
  s = dct_settings(4, 2000, 10);
  EXPECT_THROW(s.validate(), Error);
  s = dct_settings(20, 50, 25);  // more blocks than GRU layers may have
  EXPECT_NO_THROW(s.validate());
}

}  // namespace
}  // namespace motiongen::generator
