// The generator evaluation on a tiny walk model: which clips and horizons
// count, the baselines against values worked out from the clips themselves,
// and the JSON report.
#include "motiongen/eval/generator_eval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/foot_skating.h"
#include "support/test_data.h"

namespace motiongen::eval {
namespace {

enum MethodIndex { kModel, kZeroVelocity, kConstantVelocity, kSeedMean, kNearestNeighbour };

class GeneratorEval : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!test::have_data()) return;
    const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
    generator::Settings s;
    s.hidden = 8;
    s.layers = 1;
    s.epochs = 1;
    s.rollout = 4;
    s.threads = 1;
    std::vector<generator::TrainingClip> train;
    for (const char* trial : {"35_04", "35_05"})
      train.push_back({trial, load_amc(test::data_path(std::string("cmu/35/") + trial + ".amc"), sk)});
    model_ = new generator::Model(generator::train(train, "walk", s));
    test_ = new std::vector<DatasetClip>;
    for (const char* path : {"cmu/35/35_01.amc", "cmu/35/35_02.amc"})  // 358 and 406 frames
      test_->push_back({test::manifest().find(path), load_amc(test::data_path(path), sk)});
  }
  static void TearDownTestSuite() {
    delete model_;
    delete test_;
    model_ = nullptr;
    test_ = nullptr;
  }
  static GeneratorEvalSettings settings() {
    GeneratorEvalSettings s;
    s.seed_frames = 240;
    s.horizons = {50, 150, 200};
    s.match_frames = 60;
    return s;
  }
  static const generator::Model* model_;
  static std::vector<DatasetClip>* test_;
};
const generator::Model* GeneratorEval::model_ = nullptr;
std::vector<DatasetClip>* GeneratorEval::test_ = nullptr;

double wrapped(double degrees) { return std::remainder(degrees, 360.0); }

TEST_F(GeneratorEval, CountsTheClipsEachHorizonAllows) {
  MOTIONGEN_REQUIRE_DATA();
  // After a 240-frame seed, 35_01 has 118 frames left, 35_02 166.
  std::vector<DatasetClip> clips = *test_;
  clips.push_back({nullptr, frame_range((*test_)[0].clip, 0, 289)});  // under seed + shortest horizon: skipped
  const GeneratorReport r = evaluate_generator(*model_, clips, {}, settings());
  EXPECT_EQ(r.style, "walk");
  EXPECT_EQ(r.horizons, (std::vector<int>{50, 150, 200}));
  EXPECT_EQ(r.clips_used, (std::vector<int>{2, 1, 0}));
  ASSERT_EQ(r.clips.size(), 2u);
  EXPECT_EQ(r.clips[0].clip, "cmu/35/35_01.amc");
  EXPECT_EQ(r.clips[0].horizons, (std::vector<int>{50}));
  EXPECT_EQ(r.clips[1].horizons, (std::vector<int>{50, 150}));
  ASSERT_EQ(r.methods.size(), 5u);
  const char* names[] = {"model", "zero_velocity", "constant_velocity", "seed_mean", "nearest_neighbour"};
  for (int m = 0; m < 5; ++m) {
    SCOPED_TRACE(names[m]);
    const MethodErrors& e = r.methods[static_cast<std::size_t>(m)];
    EXPECT_EQ(e.name, names[m]);
    // Means over the clips that reach each horizon; none reach 200.
    EXPECT_NEAR(e.mse[0],
                (r.clips[0].mse[static_cast<std::size_t>(m)][0] + r.clips[1].mse[static_cast<std::size_t>(m)][0]) / 2,
                1e-12);
    EXPECT_NEAR(e.rmse_deg[1], r.clips[1].rmse_deg[static_cast<std::size_t>(m)][1], 1e-12);
    EXPECT_TRUE(std::isnan(e.mse[2]));
    EXPECT_TRUE(std::isnan(e.rmse_deg[2]));
    EXPECT_TRUE(std::isfinite(e.mse[0]) && e.mse[0] > 0);
  }
}

// Zero velocity holds the seed's last frame: its error written out from the
// definitions (rotations wrapped to +-180 degrees; the MSE weighs each channel
// by normalised_scales).
TEST_F(GeneratorEval, ZeroVelocityErrorFromItsDefinition) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip& clip = (*test_)[1].clip;
  const GeneratorReport r = evaluate_generator(*model_, {(*test_)[1]}, {}, settings());
  const std::vector<double> scale = normalised_scales(*model_, clip);
  for (int h : {50, 150}) {
    double rmse = 0, mse = 0;
    for (int f = 0; f < h; ++f) {
      double squares = 0, weighted = 0;
      int rotations = 0, weights = 0;
      for (int c = 0; c < clip.channels(); ++c) {
        const bool rotation = is_rotation_channel(clip.channel_names()[static_cast<std::size_t>(c)]);
        double d = static_cast<double>(clip.at(239, c)) - clip.at(240 + f, c);
        if (rotation) {
          d = wrapped(d);
          squares += d * d;
          ++rotations;
        }
        if (scale[static_cast<std::size_t>(c)] > 0) {
          weighted += d * d * scale[static_cast<std::size_t>(c)] * scale[static_cast<std::size_t>(c)];
          ++weights;
        }
      }
      EXPECT_EQ(rotations, 59);
      rmse += std::sqrt(squares / rotations) / h;
      mse += weighted / weights / h;
    }
    const std::size_t at = h == 50 ? 0 : 1;
    EXPECT_NEAR(r.clips[0].rmse_deg[kZeroVelocity][at], rmse, 1e-9) << h;
    EXPECT_NEAR(r.clips[0].mse[kZeroVelocity][at], mse, 1e-12) << h;
  }
}

TEST_F(GeneratorEval, NearestNeighbourNeverUsesTheClipItPredicts) {
  MOTIONGEN_REQUIRE_DATA();
  GeneratorEvalSettings s = settings();
  s.horizons = {50};
  // An empty database: the last frame is held, as zero velocity does.
  const GeneratorReport none = evaluate_generator(*model_, *test_, {}, s);
  for (const ClipErrors& c : none.clips) {
    EXPECT_EQ(c.mse[kNearestNeighbour], c.mse[kZeroVelocity]);
    EXPECT_EQ(c.rmse_deg[kNearestNeighbour], c.rmse_deg[kZeroVelocity]);
  }
  // The test clips as the database: each is matched in the other.
  const GeneratorReport other = evaluate_generator(*model_, *test_, *test_, s);
  for (const ClipErrors& c : other.clips) EXPECT_GT(c.rmse_deg[kNearestNeighbour][0], 0.1) << c.clip;
  // The same take under another row is found, and continues exactly as the truth.
  ManifestRow copy = *(*test_)[0].row;
  copy.path = "copy of 35_01";
  const GeneratorReport self = evaluate_generator(*model_, {(*test_)[0]}, {{&copy, (*test_)[0].clip}}, s);
  ASSERT_EQ(self.clips.size(), 1u);
  EXPECT_LT(self.clips[0].rmse_deg[kNearestNeighbour][0], 1e-4);
  EXPECT_LT(self.clips[0].mse[kNearestNeighbour][0], 1e-9);
}

// A clip whose every channel rises 0.1 per frame: constant velocity is exact,
// the seed mean (frame 119.5's value) is 0.1 * (120.5 + f) degrees off at
// frame f after the seed, 14.5 on average over 50 frames.
TEST_F(GeneratorEval, BaselinesOnALinearClip) {
  MOTIONGEN_REQUIRE_DATA();
  Clip linear = (*test_)[0].clip;
  for (int f = 0; f < linear.frames(); ++f)
    for (int c = 0; c < linear.channels(); ++c) linear.at(f, c) = static_cast<float>(0.1 * f + c % 7);
  GeneratorEvalSettings s = settings();
  s.horizons = {50};
  const GeneratorReport r = evaluate_generator(*model_, {{nullptr, linear}}, {}, s);
  ASSERT_EQ(r.clips.size(), 1u);
  EXPECT_EQ(r.clips[0].clip, "");
  EXPECT_LT(r.clips[0].rmse_deg[kConstantVelocity][0], 1e-3);
  EXPECT_NEAR(r.clips[0].rmse_deg[kSeedMean][0], 14.5, 1e-3);
  EXPECT_NEAR(r.clips[0].rmse_deg[kZeroVelocity][0], 0.1 * (1 + 50) / 2.0, 1e-3);  // 0.1 (f + 1), f = 0..49
}

TEST_F(GeneratorEval, NormalisedScalesLeaveOutWhatTheModelCannotWeigh) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip& clip = (*test_)[0].clip;
  const std::vector<double> scale = normalised_scales(*model_, clip);
  ASSERT_EQ(scale.size(), static_cast<std::size_t>(clip.channels()));
  // Root positions are no model feature (it has velocities); height is.
  EXPECT_EQ(scale[static_cast<std::size_t>(clip.find_channel("root.tx"))], 0.0);
  EXPECT_EQ(scale[static_cast<std::size_t>(clip.find_channel("root.tz"))], 0.0);
  float lo = 0, hi = 0;
  ASSERT_TRUE(model_->training_range("root.height", &lo, &hi));
  EXPECT_DOUBLE_EQ(scale[static_cast<std::size_t>(clip.find_channel("root.ty"))], 1.0 / (static_cast<double>(hi) - lo));
  int kept = 0, dropped = 0;
  for (int c = 0; c < clip.channels(); ++c) {
    const std::string& name = clip.channel_names()[static_cast<std::size_t>(c)];
    if (!is_rotation_channel(name)) continue;
    ASSERT_TRUE(model_->training_range(name, &lo, &hi)) << name;
    const double span = static_cast<double>(hi) - lo;
    if (span >= 1.0) {
      EXPECT_DOUBLE_EQ(scale[static_cast<std::size_t>(c)], 1.0 / span) << name;
      ++kept;
    } else {
      EXPECT_EQ(scale[static_cast<std::size_t>(c)], 0.0) << name << " spans " << span << " degrees";
      ++dropped;
    }
  }
  EXPECT_EQ(kept + dropped, 59);
  EXPECT_GT(kept, 30);
  // A channel the model does not have.
  const Clip extra = concat_channels(
      clip, Clip(nullptr, {"prop.rx"}, clip.fps(), std::vector<float>(static_cast<std::size_t>(clip.frames()), 5.0f)));
  EXPECT_EQ(normalised_scales(*model_, extra).back(), 0.0);
}

TEST_F(GeneratorEval, FootSkatingOfTheRealFramesIsTheirsAndTheMeanIsOverClipsWithContact) {
  MOTIONGEN_REQUIRE_DATA();
  const GeneratorReport r = evaluate_generator(*model_, *test_, {}, settings());
  ASSERT_EQ(r.clips.size(), test_->size());
  double model = 0, real = 0;
  int n = 0;
  for (std::size_t i = 0; i < r.clips.size(); ++i) {
    const Clip& clip = (*test_)[i].clip;
    const int h = std::min(200, clip.frames() - 240);
    const FootSkating want = foot_skating(frame_range(clip, 240, h));
    if (want.found)
      EXPECT_DOUBLE_EQ(r.clips[i].skating_real, want.speed);
    else
      EXPECT_TRUE(std::isnan(r.clips[i].skating_real));
    if (std::isfinite(r.clips[i].skating_real) && std::isfinite(r.clips[i].skating_model)) {
      model += r.clips[i].skating_model;
      real += r.clips[i].skating_real;
      ++n;
    }
  }
  ASSERT_EQ(r.skating_clips, n);
  if (n > 0) {
    EXPECT_NEAR(r.skating_real, real / n, 1e-12);
    EXPECT_NEAR(r.skating_model, model / n, 1e-12);
  }
  const nlohmann::json j = nlohmann::json::parse(generator_report_json(r));
  EXPECT_EQ(j["foot_skating"]["clips"], n);
  EXPECT_EQ(j["foot_skating"]["unit"], "rest leg lengths per second");
  EXPECT_TRUE(j["per_clip"][0]["foot_skating"].contains("model"));
}

TEST_F(GeneratorEval, JsonHasEveryMethodAndNullForHorizonsWithoutClips) {
  MOTIONGEN_REQUIRE_DATA();
  GeneratorReport r = evaluate_generator(*model_, *test_, {}, settings());
  nlohmann::json j = nlohmann::json::parse(generator_report_json(r));
  EXPECT_EQ(j["style"], "walk");
  EXPECT_EQ(j["horizons"], nlohmann::json({50, 150, 200}));
  EXPECT_EQ(j["clips_used"], nlohmann::json({2, 1, 0}));
  EXPECT_FALSE(j.contains("nearest_neighbour_database"));
  for (const char* m : {"model", "zero_velocity", "constant_velocity", "seed_mean", "nearest_neighbour"}) {
    SCOPED_TRACE(m);
    ASSERT_EQ(j[m]["mse"].size(), 3u);
    EXPECT_TRUE(j[m]["mse"][2].is_null());
    EXPECT_TRUE(j[m]["rmse_deg"][2].is_null());
  }
  EXPECT_DOUBLE_EQ(j["seed_mean"]["rmse_deg"][0].get<double>(), r.methods[kSeedMean].rmse_deg[0]);
  ASSERT_EQ(j["per_clip"].size(), 2u);
  EXPECT_EQ(j["per_clip"][1]["clip"], "cmu/35/35_02.amc");
  EXPECT_EQ(j["per_clip"][1]["horizons"], nlohmann::json({50, 150}));
  EXPECT_EQ(j["per_clip"][1]["model"]["mse"].size(), 2u);
  r.database = {"35_03", "35_05"};
  j = nlohmann::json::parse(generator_report_json(r));
  EXPECT_EQ(j["nearest_neighbour_database"], nlohmann::json({"35_03", "35_05"}));
}

}  // namespace
}  // namespace motiongen::eval
