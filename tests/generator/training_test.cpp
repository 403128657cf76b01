#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "generator/tiny_walk_fixture.h"
#include "motiongen/mocap/error.h"
#include "support/test_data.h"

namespace motiongen::generator {
namespace {

// The generic series path (the CMU-Mocap benchmark's): a tiny model on
// synthetic sines learns, predicts finite values inside the training range,
// keeps a constant channel, and round-trips through save/load.
std::vector<TrainingSeries> sine_series() {
  std::vector<TrainingSeries> out;
  for (int i = 0; i < 5; ++i) {
    std::vector<float> d;
    for (int t = 0; t < 160; ++t) {
      const double ph = 0.15 * t + 0.7 * i;
      d.push_back(static_cast<float>(std::sin(ph)));
      d.push_back(static_cast<float>(0.5 * std::cos(ph)));
      d.push_back(2.0f);  // constant
    }
    out.push_back({"s" + std::to_string(i), Clip(nullptr, {"a", "b", "c"}, 25.0, std::move(d), AngleUnit::radians)});
  }
  return out;
}

Settings tiny_series() {
  Settings s;
  s.hidden = 16;
  s.layers = 1;
  s.dropout = 0;
  s.epochs = 6;
  s.window = 20;
  s.rate_step = 1;
  s.rollout = 5;
  s.window_stride = 2;
  s.batch = 16;
  s.lr = 1e-2;
  s.threads = 1;
  s.seed = 3;
  return s;
}

TEST(GeneratorSeries, TrainsPredictsAndRoundTrips) {
  const auto series = sine_series();
  TrainReport rep;
  const Model m = train_series(series, "sines", tiny_series(), &rep);
  ASSERT_EQ(rep.epochs.size(), 6u);
  EXPECT_EQ(rep.val_clips.size(), 1u);
  EXPECT_LT(rep.epochs.back().train_loss, rep.epochs.front().train_loss);
  EXPECT_DOUBLE_EQ(m.fps(), 25.0);
  EXPECT_EQ(m.feature_names(), (std::vector<std::string>{"a", "b", "c"}));
  const std::vector<float>& w = series[0].features.data();
  const int steps = 12;
  const std::vector<float> p = m.predict_series(w.data(), 30, steps);  // the last 20 rows are the context
  ASSERT_EQ(p.size(), static_cast<std::size_t>(steps * 3));
  for (int k = 0; k < steps; ++k) {
    EXPECT_TRUE(std::isfinite(p[static_cast<std::size_t>(3 * k)]));
    EXPECT_GE(p[static_cast<std::size_t>(3 * k)], m.feature_min()[0] - 1e-5f);
    EXPECT_LE(p[static_cast<std::size_t>(3 * k)], m.feature_max()[0] + 1e-5f);
    EXPECT_FLOAT_EQ(p[static_cast<std::size_t>(3 * k + 2)], 2.0f);
  }
  // Better than repeating the last frame on the next few steps of a sine.
  double model_err = 0, zero_err = 0;
  for (int k = 0; k < 5; ++k) {
    const float truth = w[static_cast<std::size_t>(3 * (30 + k))], last = w[static_cast<std::size_t>(3 * 29)];
    model_err += std::abs(p[static_cast<std::size_t>(3 * k)] - truth);
    zero_err += std::abs(last - truth);
  }
  EXPECT_LT(model_err, zero_err);
  // Deterministic, and the saved model predicts the same.
  EXPECT_EQ(train_series(series, "sines", tiny_series()).predict_series(w.data(), 30, steps), p);
  const std::string path = ::testing::TempDir() + "/sines.gen";
  m.save(path);
  const Model c = Model::load(path);
  EXPECT_EQ(c.feature_names(), m.feature_names());
  EXPECT_EQ(c.predict_series(w.data(), 30, steps), p);
  EXPECT_THROW(m.predict_series(w.data(), 0, steps), Error);
  // One scale for all channels (and a zero output layer to start from): the
  // spans are equal and the settings survive save/load.
  Settings u = tiny_series();
  u.uniform_scale = true;
  u.zero_init_output = true;
  u.epochs = 1;
  const Model um = train_series(series, "sines", u);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(um.feature_max()[k] - um.feature_min()[k], um.feature_max()[0] - um.feature_min()[0], 1e-5f);
  EXPECT_GT(um.feature_max()[0] - um.feature_min()[0], 1.9f);
  um.save(path);
  const Model ul = Model::load(path);
  EXPECT_TRUE(ul.settings().uniform_scale);
  EXPECT_TRUE(ul.settings().zero_init_output);
  EXPECT_EQ(ul.predict_series(w.data(), 30, steps), um.predict_series(w.data(), 30, steps));
  // Mixed layouts are an error.
  auto bad = series;
  bad[1].features = Clip(nullptr, {"a", "b"}, 25.0, std::vector<float>(20, 0.0f));
  EXPECT_THROW(train_series(bad, "sines", tiny_series()), Error);
}

TEST_F(TinyWalk, TempoAndMirroredCopiesAddTrainingWindowsAndAreSaved) {
  MOTIONGEN_REQUIRE_DATA();
  Settings s = tiny();
  s.epochs = 1;
  TrainReport one, three;
  train(*clips_, "walk", s, &one);
  s.tempo = {0.8, 1.0, 1.25};
  const Model m = train(*clips_, "walk", s, &three);
  // Slower copies are longer, faster ones shorter: about three times the windows.
  EXPECT_GT(three.train_windows, 2.7 * one.train_windows);
  EXPECT_LT(three.train_windows, 3.3 * one.train_windows);
  EXPECT_EQ(three.val_clips, one.val_clips);  // copies stay with their trial
  const std::string path = ::testing::TempDir() + "/walk-tempo.gen";
  m.save(path);
  EXPECT_EQ(Model::load(path).settings().tempo, s.tempo);
  // Mirrored copies: twice the windows, kept with their trial, saved.
  TrainReport mirrored;
  Settings sm = tiny();
  sm.epochs = 1;
  sm.mirror = true;
  const Model mm = train(*clips_, "walk", sm, &mirrored);
  EXPECT_EQ(mirrored.train_windows, 2 * one.train_windows);
  EXPECT_EQ(mirrored.val_clips, one.val_clips);
  mm.save(path);
  EXPECT_TRUE(Model::load(path).settings().mirror);
  s.tempo = {};
  EXPECT_THROW(s.validate(), Error);
  s.tempo = {0.1};
  EXPECT_THROW(s.validate(), Error);
  s.tempo = {1.0, 1.0};
  EXPECT_THROW(s.validate(), Error);
}

// kAutoRollout: train() and train_series() resolve it and report the value.
TEST_F(TinyWalk, AutoRolloutIsResolvedAndReported) {
  MOTIONGEN_REQUIRE_DATA();
  Settings s = tiny();
  s.epochs = 1;
  s.rollout = Settings::kAutoRollout;
  TrainReport rep;
  const Model m = train(*clips_, "walk", s, &rep);
  EXPECT_EQ(rep.rollout, resolve_rollout(s, *clips_));
  EXPECT_EQ(m.settings().rollout, rep.rollout);
  EXPECT_EQ(rep.rollout, kMaxAutoRollout);  // the walks are long enough for the longest
  s.rollout = 4;
  TrainReport fixed;
  train(*clips_, "walk", s, &fixed);
  EXPECT_EQ(fixed.rollout, 4);
}

TEST_F(TinyWalk, TheTimeBudgetEndsAnEpochAfterTheBatchThatPassesIt) {
  MOTIONGEN_REQUIRE_DATA();
  Settings s = tiny();
  s.epochs = 3;
  s.batch = 1;
  s.max_minutes = 1e-9;  // passed by the first batch
  TrainReport rep;
  const Model m = train(*clips_, "walk", s, &rep);
  EXPECT_TRUE(rep.stopped_by_budget);
  ASSERT_EQ(rep.epochs.size(), 1u);  // the cut epoch is validated and counts
  EXPECT_EQ(rep.last_epoch_batches, 1);
  EXPECT_EQ(rep.batches_per_epoch, rep.train_windows);
  EXPECT_GT(rep.batches_per_epoch, 1);
  EXPECT_TRUE(std::isfinite(rep.epochs[0].val_loss));
  // Without a budget every epoch runs whole.
  s.max_minutes = 0;
  s.epochs = 1;
  s.batch = 64;
  TrainReport whole;
  train(*clips_, "walk", s, &whole);
  EXPECT_FALSE(whole.stopped_by_budget);
  EXPECT_EQ(whole.last_epoch_batches, whole.batches_per_epoch);
  EXPECT_EQ(whole.batches_per_epoch, (whole.train_windows + 63) / 64);
}

TEST(GeneratorSeries, AutoRolloutOnSeries) {
  Settings s = tiny_series();
  s.epochs = 1;
  s.rollout = Settings::kAutoRollout;
  s.window = 150;  // sines of 160 frames: 10 frames beyond the window
  TrainReport rep;
  const Model m = train_series(sine_series(), "sines", s, &rep);
  EXPECT_EQ(rep.rollout, 10);
  EXPECT_EQ(m.settings().rollout, 10);
}

}  // namespace
}  // namespace motiongen::generator
