#include "generator/generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "features/features.h"
#include "mocap/amc.h"
#include "mocap/asf.h"
#include "mocap/bvh.h"
#include "mocap/convert.h"
#include "mocap/error.h"
#include "mocap/io.h"
#include "support/test_data.h"

namespace motiongen::generator {
namespace {

TEST(GeneratorGolden, GruForwardEqualsPyTorch) {
  std::ifstream in(std::string(MOTIONGEN_SOURCE_DIR) + "/tests/golden/gru_tiny.json");
  ASSERT_TRUE(in);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["cases"].size(), 2u);
  for (const auto& c : j["cases"]) {
    Settings s;
    s.arch = c["residual"].get<bool>() ? Arch::residual : Arch::paper;
    s.relu_output = c["relu"].get<bool>();
    s.layers = c["layers"].get<int>();
    s.hidden = c["hidden"].get<int>();
    s.dropout = 0;
    std::vector<std::string> names;
    for (int k = 0; k < c["features"].get<int>(); ++k) names.push_back("f" + std::to_string(k));
    std::vector<std::pair<std::string, std::vector<float>>> tensors;
    for (const auto& [name, data] : c["tensors"].items()) tensors.emplace_back(name, data.get<std::vector<float>>());
    Model m = Model::from_parameters(s, names, tensors);
    EXPECT_EQ(m.inference(), Inference::fast);
    for (const Inference inf : {Inference::fast, Inference::libtorch}) {
      m.set_inference(inf);
      const auto got = m.next_frame(c["input"].get<std::vector<float>>(), c["frames"].get<int>());
      const auto want = c["output"].get<std::vector<float>>();
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t k = 0; k < got.size(); ++k)
        EXPECT_NEAR(got[k], want[k], 1e-5) << "output " << k << (inf == Inference::fast ? " (fast)" : " (libtorch)");
    }
  }
}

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
  const std::size_t F = static_cast<std::size_t>(features), H = static_cast<std::size_t>(s.hidden);
  std::vector<std::pair<std::string, std::vector<float>>> tensors;
  for (int l = 0; l < s.layers; ++l) {
    const std::string k = std::to_string(l);
    tensors.emplace_back("gru.weight_ih_l" + k, tensor(3 * H * (l == 0 ? F : H)));
    tensors.emplace_back("gru.weight_hh_l" + k, tensor(3 * H * H));
    tensors.emplace_back("gru.bias_ih_l" + k, tensor(3 * H));
    tensors.emplace_back("gru.bias_hh_l" + k, tensor(3 * H));
  }
  tensors.emplace_back("dense.weight", tensor(F * H));
  tensors.emplace_back("dense.bias", tensor(F));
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
    const std::string what = std::to_string(c.layers) + "x" + std::to_string(c.hidden) + (c.paper ? " paper" : " residual");
    m.set_inference(Inference::libtorch);
    const auto want_next = m.next_frame(w, frames);
    const auto want = m.predict_series(w.data(), frames, steps, std::numeric_limits<float>::infinity());
    const auto want_clamped = m.predict_series(w.data(), frames, steps);
    m.set_inference(Inference::fast);
    const auto got_next = m.next_frame(w, frames);
    const auto got = m.predict_series(w.data(), frames, steps, std::numeric_limits<float>::infinity());
    const auto got_clamped = m.predict_series(w.data(), frames, steps);
    ASSERT_EQ(got_next.size(), want_next.size());
    for (std::size_t k = 0; k < got_next.size(); ++k) EXPECT_NEAR(got_next[k], want_next[k], 1e-5) << what << " output " << k;
    ASSERT_EQ(got.size(), want.size());
    ASSERT_EQ(got_clamped.size(), want_clamped.size());
    double worst = 0;
    for (std::size_t k = 0; k < got.size(); ++k) {
      const double tol = 1e-5 * std::max(1.0, std::abs(static_cast<double>(want[k])));
      ASSERT_NEAR(got[k], want[k], tol) << what << " step " << k / static_cast<std::size_t>(c.features);
      ASSERT_NEAR(got_clamped[k], want_clamped[k], 1e-5) << what << " clamped, step " << k / static_cast<std::size_t>(c.features);
      worst = std::max(worst, std::abs(static_cast<double>(got[k]) - want[k]));
    }
    char diff[32];
    std::snprintf(diff, sizeof diff, "%.3g", worst);
    RecordProperty("max_abs_diff_" + std::to_string(c.layers) + "x" + std::to_string(c.hidden) + (c.paper ? "_paper" : "_residual"), diff);
  }
}

class TinyWalk : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sk_ = new std::shared_ptr<const Skeleton>(load_asf(test::data_path("cmu/35/35.asf")));
    clips_ = new std::vector<TrainingClip>;
    for (const char* t : {"35_01", "35_02", "35_03", "35_04"})
      clips_->push_back({t, load_amc(test::data_path(std::string("cmu/35/") + t + ".amc"), *sk_)});
  }
  static void TearDownTestSuite() {
    delete clips_;
    delete sk_;
  }
  static Settings tiny() {
    Settings s;
    s.hidden = 8;
    s.layers = 1;
    s.epochs = 2;
    s.window = 60;
    s.rollout = 4;
    s.threads = 1;
    s.seed = 7;
    return s;
  }
  static std::vector<TrainingClip>* clips_;
  static std::shared_ptr<const Skeleton>* sk_;
};
std::vector<TrainingClip>* TinyWalk::clips_ = nullptr;
std::shared_ptr<const Skeleton>* TinyWalk::sk_ = nullptr;

TEST_F(TinyWalk, TenThousandFramesStayFiniteInRangeAndLoadAsAmcAndBvh) {
  TrainReport rep;
  const Model m = train(*clips_, "walk", tiny(), &rep);
  EXPECT_EQ(rep.epochs.size(), 2u);
  EXPECT_EQ(rep.val_clips.size(), 1u);
  EXPECT_GT(rep.train_windows, 0);
  const Clip& seed = (*clips_)[0].clip;
  const Clip gen = m.generate(seed, 10000);
  ASSERT_EQ(gen.frames(), 10000);
  // Every rotational channel stays within the training range (up to the
  // whole-turn median shift of the features).
  std::vector<float> lo, hi;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < clips_->size(); ++i) {
    if (std::find(rep.val_clips.begin(), rep.val_clips.end(), (*clips_)[i].id) != rep.val_clips.end()) continue;
    const Clip f = generator_features((*clips_)[i].clip, m.settings().root);
    if (names.empty()) {
      names = f.channel_names();
      lo.assign(names.size(), 1e30f);
      hi.assign(names.size(), -1e30f);
    }
    for (int t = 0; t < f.frames(); ++t)
      for (int c = 0; c < f.channels(); ++c) {
        lo[static_cast<std::size_t>(c)] = std::min(lo[static_cast<std::size_t>(c)], f.at(t, c));
        hi[static_cast<std::size_t>(c)] = std::max(hi[static_cast<std::size_t>(c)], f.at(t, c));
      }
  }
  int checked = 0;
  for (int c = 0; c < gen.channels(); ++c) {
    const std::string& name = gen.channel_names()[static_cast<std::size_t>(c)];
    const auto it = std::find(names.begin(), names.end(), name == "root.ty" ? std::string("root.height") : name);
    for (int f = 0; f < gen.frames(); ++f) {
      ASSERT_TRUE(std::isfinite(gen.at(f, c))) << name << " frame " << f;
      if (it == names.end()) continue;
      const std::size_t k = static_cast<std::size_t>(it - names.begin());
      ASSERT_GE(gen.at(f, c), lo[k] - 1e-3f) << name << " frame " << f;
      ASSERT_LE(gen.at(f, c), hi[k] + 1e-3f) << name << " frame " << f;
    }
    checked += it == names.end() ? 0 : 1;
  }
  EXPECT_EQ(checked, 57);  // 56 rotational DOF below the root + root height (root.ty)
  // The root's pitch and roll (its heading is free) stay in range too.
  ASSERT_EQ(m.settings().root, RootFrame::heading);
  const features::RootHeading split(*seed.skeleton());
  const std::size_t pitch = static_cast<std::size_t>(std::find(names.begin(), names.end(), "root.pitch") - names.begin());
  const std::size_t roll = static_cast<std::size_t>(std::find(names.begin(), names.end(), "root.roll") - names.begin());
  ASSERT_LT(roll, names.size());
  for (int f = 0; f < gen.frames(); f += 7) {
    const auto h = split.split(gen.row(f), gen.angle_unit());
    ASSERT_GE(h[1], lo[pitch] - 1e-2f) << f;
    ASSERT_LE(h[1], hi[pitch] + 1e-2f) << f;
    ASSERT_GE(h[2], lo[roll] - 1e-2f) << f;
    ASSERT_LE(h[2], hi[roll] + 1e-2f) << f;
  }
  // The root moves forward: a walk covers ground.
  const int tz = gen.find_channel("root.tz"), tx = gen.find_channel("root.tx");
  const double travelled = std::hypot(gen.at(9999, tx) - gen.at(0, tx), gen.at(9999, tz) - gen.at(0, tz));
  EXPECT_GT(travelled, 1.0);
  // Written and read back by the foundation's readers.
  const Clip amc = parse_amc(write_amc(gen), *sk_);
  EXPECT_EQ(amc.frames(), 10000);
  const Clip bvh = parse_bvh(write_bvh(acclaim_to_bvh(gen)));
  EXPECT_EQ(bvh.frames(), 10000);
}

TEST_F(TinyWalk, SameSeedSameWeightsAndSaveLoadRoundTrip) {
  const Model a = train(*clips_, "walk", tiny());
  const Model b = train(*clips_, "walk", tiny());
  const Clip& seed = (*clips_)[1].clip;
  const Clip ga = a.generate(seed, 200), gb = b.generate(seed, 200);
  EXPECT_EQ(ga.data(), gb.data());
  const std::string path = ::testing::TempDir() + "/walk.gen";
  a.save(path);
  const Model c = Model::load(path);
  EXPECT_EQ(c.style(), "walk");
  EXPECT_EQ(c.generate(seed, 200).data(), ga.data());
  std::string bytes = read_file(path);
  bytes[bytes.size() / 2] ^= 1;
  write_file_atomic(path + ".bad", bytes);
  EXPECT_THROW(Model::load(path + ".bad"), Error);
  write_file_atomic(path + ".bad", bytes.substr(0, 40));
  EXPECT_THROW(Model::load(path + ".bad"), Error);
}

// generate() of a trained model on the fast path against the libtorch path:
// the same frames within 1e-3 (degrees for rotations, the skeleton's length
// units for the root, which integrates the velocities over the frames).
TEST_F(TinyWalk, FastGenerateEqualsLibtorchGenerate) {
  Settings s = tiny();
  s.layers = 2;
  s.hidden = 24;
  s.epochs = 1;
  Model m = train(*clips_, "walk", s);
  const Clip& seed = (*clips_)[1].clip;
  const Clip fast = m.generate(seed, 400);
  m.set_inference(Inference::libtorch);
  const Clip ref = m.generate(seed, 400);
  ASSERT_EQ(fast.frames(), ref.frames());
  ASSERT_EQ(fast.channels(), ref.channels());
  double worst = 0;
  for (int f = 0; f < ref.frames(); ++f)
    for (int c = 0; c < ref.channels(); ++c) {
      ASSERT_NEAR(fast.at(f, c), ref.at(f, c), 1e-3) << ref.channel_names()[static_cast<std::size_t>(c)] << " frame " << f;
      worst = std::max(worst, std::abs(static_cast<double>(fast.at(f, c)) - ref.at(f, c)));
    }
  char diff[32];
  std::snprintf(diff, sizeof diff, "%.3g", worst);
  RecordProperty("max_abs_diff", diff);
  // The sequence and repair paths, which call generate(), agree as well.
  const Clip rep_ref = repair(m, seed, {"lfemur"}, 100, 159);
  m.set_inference(Inference::fast);
  const Clip rep_fast = repair(m, seed, {"lfemur"}, 100, 159);
  for (int f = 100; f <= 159; ++f)
    for (int c = 0; c < seed.channels(); ++c) ASSERT_NEAR(rep_fast.at(f, c), rep_ref.at(f, c), 1e-3) << "frame " << f;
}

TEST_F(TinyWalk, BankSequenceAndRepair) {
  const Model m = train(*clips_, "walk", tiny());
  namespace fs = std::filesystem;
  const std::string dir = ::testing::TempDir() + "/bank";
  fs::remove_all(dir);
  fs::create_directories(dir);
  m.save(dir + "/a.gen");
  write_file_atomic(dir + "/notes.txt", "not a model");
  const Bank bank = load_bank(dir);
  ASSERT_EQ(bank.models.size(), 1u);
  ASSERT_NE(bank.find("walk"), nullptr);
  EXPECT_EQ(bank.find("run"), nullptr);
  m.save(dir + "/b.gen");
  try {
    load_bank(dir);
    ADD_FAILURE() << "two models of one style accepted";
  } catch (const Error& e) {
    EXPECT_NE(e.reason().find("a.gen"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("b.gen"), std::string::npos) << e.what();
  }
  const Clip& clip = (*clips_)[0].clip;
  const Clip seq = generate_sequence(clip, {{&m, 50}, {&m, 30}});
  EXPECT_EQ(seq.frames(), clip.frames() + 80);
  EXPECT_EQ(std::vector<float>(seq.row(0), seq.row(clip.frames())), clip.data());

  // Repair touches only the missing bones inside the gap.
  const Clip fixed = repair(m, clip, {"lfemur"}, 100, 159);
  const int c0 = clip.skeleton()->bone(clip.skeleton()->find_bone("lfemur")).first_channel;
  int changed_outside = 0, changed_inside = 0;
  for (int f = 0; f < clip.frames(); ++f)
    for (int c = 0; c < clip.channels(); ++c) {
      const bool diff = fixed.at(f, c) != clip.at(f, c);
      const bool in_gap = f >= 100 && f <= 159 && c >= c0 && c < c0 + 3;
      (in_gap ? changed_inside : changed_outside) += diff ? 1 : 0;
    }
  EXPECT_EQ(changed_outside, 0);
  EXPECT_GT(changed_inside, 100);
  EXPECT_THROW(repair(m, clip, {"lfemur"}, 0, 10), Error);
  EXPECT_THROW(repair(m, clip, {"nobone"}, 5, 10), Error);
  // The interpolation baselines are exact on a straight line.
  Clip line = clip;
  for (int f = 0; f < line.frames(); ++f) line.at(f, c0) = static_cast<float>(f);
  EXPECT_FLOAT_EQ(repair_linear(line, {"lfemur"}, 10, 20).at(15, c0), 15.0f);
  EXPECT_NEAR(repair_cubic(line, {"lfemur"}, 10, 20).at(15, c0), 15.0f, 1e-3);
}

// With and without the weight average (whose state the checkpoint carries).
TEST_F(TinyWalk, ResumeFromACheckpointGivesTheUninterruptedResult) {
  std::vector<std::vector<float>> generated;
  for (double ema : {0.0, 0.9}) {
    Settings s = tiny();
    s.epochs = 4;
    s.dropout = 0.3;  // dropout draws from torch's generator: its state must be resumed too
    s.layers = 2;
    s.ema = ema;
    const Model full = train(*clips_, "walk", s);
    Settings first = s;
    first.epochs = 2;
    first.checkpoint = ::testing::TempDir() + "/walk-ema" + std::to_string(ema) + ".ckpt";
    train(*clips_, "walk", first);  // "killed" after epoch 2
    TrainReport rep;
    const Model resumed = train(*clips_, "walk", s, &rep, {}, first.checkpoint);
    EXPECT_EQ(rep.epochs.size(), 4u);
    const Clip& seed = (*clips_)[2].clip;
    EXPECT_EQ(resumed.generate(seed, 100).data(), full.generate(seed, 100).data()) << "ema " << ema;
    generated.push_back(full.generate(seed, 100).data());
    EXPECT_EQ(full.settings().ema, ema);
    // A checkpoint of other settings is refused.
    Settings other = s;
    other.window = 40;
    EXPECT_THROW(train(*clips_, "walk", other, nullptr, {}, first.checkpoint), Error);
    if (ema > 0) {  // one made without the average cannot resume with it
      Settings plain = first;
      plain.ema = 0;
      plain.checkpoint = ::testing::TempDir() + "/walk-plain.ckpt";
      train(*clips_, "walk", plain);
      EXPECT_THROW(train(*clips_, "walk", s, nullptr, {}, plain.checkpoint), Error);
      Settings without = s;  // nor one made with it without it
      without.ema = 0;
      EXPECT_THROW(train(*clips_, "walk", without, nullptr, {}, first.checkpoint), Error);
    }
  }
  EXPECT_NE(generated[0], generated[1]) << "the averaged weights are the raw ones";
}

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

// The clip turned by `degrees` about the vertical: the root's heading and
// its horizontal position rotated, everything else as it was.
Clip turned(const Clip& clip, double degrees) {
  Clip out = clip;
  const features::RootHeading split(*clip.skeleton());
  const int tx = clip.find_channel("root.tx"), tz = clip.find_channel("root.tz");
  const double c = std::cos(deg2rad(degrees)), sn = std::sin(deg2rad(degrees));
  for (int f = 0; f < clip.frames(); ++f) {
    auto h = split.split(clip.row(f), clip.angle_unit());
    h[0] += degrees;
    split.compose(h, out.row(f), clip.angle_unit());
    const double x = clip.at(f, tx), z = clip.at(f, tz);
    out.at(f, tx) = static_cast<float>(c * x + sn * z);
    out.at(f, tz) = static_cast<float>(-sn * x + c * z);
  }
  return out;
}

TEST_F(TinyWalk, HeadingFrameFeaturesAndGenerationDoNotDependOnWhichWayThePerformerFaces) {
  const Clip& seed = (*clips_)[0].clip;
  const Clip seed_turned = turned(seed, 100);
  // Features: the same whichever way the walker faces.
  const Clip fa = generator_features(seed, RootFrame::heading), fb = generator_features(seed_turned, RootFrame::heading);
  ASSERT_EQ(fa.channel_names(), fb.channel_names());
  EXPECT_EQ(fa.find_channel("root.rx"), -1);
  EXPECT_GE(fa.find_channel("root.heading_offset"), 0);
  for (int f = 0; f < fa.frames(); ++f)
    for (int c = 0; c < fa.channels(); ++c) ASSERT_NEAR(fa.at(f, c), fb.at(f, c), 2e-3) << fa.channel_names()[static_cast<std::size_t>(c)];
  // ... while the world-frame features differ.
  const Clip wa = generator_features(seed), wb = generator_features(seed_turned);
  EXPECT_GT(std::abs(wa.at(10, wa.find_channel("root.vz")) - wb.at(10, wb.find_channel("root.vz"))), 1e-3);

  Settings s = tiny();
  s.root = RootFrame::heading;
  TrainReport rep;
  const Model m = train(*clips_, "walk", s, &rep);
  EXPECT_EQ(m.settings().root, RootFrame::heading);
  // Generation from the turned seed is the generation from the seed, turned.
  const Clip ga = m.generate(seed, 300), gb = m.generate(seed_turned, 300);
  const Clip ga_turned = turned(ga, 100);
  const features::RootHeading split(*seed.skeleton());
  for (int f = 0; f < ga.frames(); f += 13) {
    const auto ha = split.split(ga_turned.row(f), ga.angle_unit()), hb = split.split(gb.row(f), gb.angle_unit());
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::remainder(ha[static_cast<std::size_t>(k)] - hb[static_cast<std::size_t>(k)], 360.0), 0, 1e-2) << f;
    for (int c = 0; c < ga.channels(); ++c) {
      const std::string& n = ga.channel_names()[static_cast<std::size_t>(c)];
      if (n == "root.rx" || n == "root.ry" || n == "root.rz") continue;
      ASSERT_NEAR(ga_turned.at(f, c), gb.at(f, c), 2e-2) << n << " frame " << f;
    }
  }
  // The root's angles continue the seed's without a jump.
  for (const char* n : {"root.rx", "root.ry", "root.rz"}) {
    const int c = seed.find_channel(n);
    EXPECT_LT(std::abs(ga.at(0, c) - seed.at(seed.frames() - 1, c)), 5.0) << n;
  }
  // Saved and loaded with its root frame; errors on the AMC root angles are
  // normalised by the world-frame ranges of the same training clips.
  const std::string path = ::testing::TempDir() + "/walk-heading.gen";
  m.save(path);
  const Model l = Model::load(path);
  EXPECT_EQ(l.settings().root, RootFrame::heading);
  EXPECT_EQ(l.generate(seed, 50).data(), m.generate(seed, 50).data());
  float lo = 0, hi = 0;
  ASSERT_TRUE(l.training_range("root.rx", &lo, &hi));
  EXPECT_LT(lo, hi);
  ASSERT_TRUE(l.training_range("root.pitch", &lo, &hi));
  EXPECT_LT(hi - lo, 40.0f);
  Settings world = tiny();
  world.root = RootFrame::world;
  EXPECT_FALSE(train(*clips_, "walk", world).training_range("root.pitch", &lo, &hi));
  EXPECT_THROW(root_frame_from_name("local"), Error);
}

TEST_F(TinyWalk, TempoAndMirroredCopiesAddTrainingWindowsAndAreSaved) {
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

TEST(GeneratorSettings, Validate) {
  Settings s;
  s.hidden = 0;
  EXPECT_THROW(s.validate(), Error);
  EXPECT_NO_THROW(Settings::paper().validate());
  EXPECT_EQ(Settings::paper().window, 240);
  EXPECT_EQ(Settings::paper().root, RootFrame::world);  // the paper's features
  EXPECT_EQ(Settings{}.root, RootFrame::heading);
  EXPECT_THROW(arch_from_name("lstm"), Error);
  for (double ema : {-0.1, 1.0}) {
    Settings bad;
    bad.ema = ema;
    EXPECT_THROW(bad.validate(), Error) << ema;
  }
}

}  // namespace
}  // namespace motiongen::generator
