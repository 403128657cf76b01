#include "motiongen/eval/generator_experiments.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"
#include "support/test_data.h"

namespace motiongen::eval {
namespace {

// A tiny walk model (seconds to train) and clips of real data.
class Experiments : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!test::have_data()) return;  // every test skips (MOTIONGEN_REQUIRE_DATA)
    const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
    std::vector<generator::TrainingClip> train;
    for (const char* t : {"35_04", "35_05"})
      train.push_back({t, load_amc(test::data_path(std::string("cmu/35/") + t + ".amc"), sk)});
    generator::Settings s;
    s.hidden = 8;
    s.layers = 1;
    s.epochs = 1;
    s.rollout = 4;
    s.threads = 1;
    bank_ = new generator::Bank;
    bank_->models.push_back(generator::train(train, "walk", s));
    bank_->models.push_back(generator::train(train, "run", s));  // a second style for the bank
    model_ = &bank_->models[0];
    test_ = new std::vector<DatasetClip>;
    for (const char* t : {"35_01", "35_02"})
      test_->push_back({nullptr, load_amc(test::data_path(std::string("cmu/35/") + t + ".amc"), sk)});
  }
  static void TearDownTestSuite() {
    delete bank_;
    delete test_;
  }
  static generator::Bank* bank_;
  static const generator::Model* model_;
  static std::vector<DatasetClip>* test_;
};
generator::Bank* Experiments::bank_ = nullptr;
const generator::Model* Experiments::model_ = nullptr;
std::vector<DatasetClip>* Experiments::test_ = nullptr;

TEST_F(Experiments, ReconstructionCountsFramesAndPoolsR2) {
  MOTIONGEN_REQUIRE_DATA();
  ReconstructionSettings s;
  s.context = 60;
  s.stride = 3;
  s.curve_channel = "rradius.rx";
  const ReconstructionReport r = reconstruct(*model_, *test_, s);
  ASSERT_EQ(r.clips.size(), 2u);
  double res = 0, tot = 0;
  for (std::size_t i = 0; i < r.clips.size(); ++i) {
    const auto& c = r.clips[i];
    const int n = (*test_)[i].clip.frames();
    EXPECT_EQ(c.frames, (n - 63 + 2) / 3);  // from frame 60 + 4 - 1
    ASSERT_EQ(c.predicted.size(), static_cast<std::size_t>(c.frames));
    ASSERT_EQ(c.actual.size(), static_cast<std::size_t>(c.frames));
    const int ch = (*test_)[i].clip.find_channel("rradius.rx");
    EXPECT_FLOAT_EQ(c.actual[0], (*test_)[i].clip.at(63, ch));
    EXPECT_TRUE(std::isfinite(c.mse) && c.mse > 0);
    EXPECT_TRUE(c.rmse_deg > 0 && c.rmse_deg < 90);
    EXPECT_GT(c.ss_tot, 0);
    res += c.ss_res;
    tot += c.ss_tot;
  }
  EXPECT_NEAR(r.r2, 1 - res / tot, 1e-12);
  EXPECT_LE(r.r2, 1.0);
  const auto j = nlohmann::json::parse(reconstruction_json(r));
  EXPECT_EQ(j["clips_used"], 2);
  EXPECT_EQ(j["per_clip"][0]["curve"]["predicted"].size(), r.clips[0].predicted.size());
  s.curve_channel = "nosuch.rx";
  EXPECT_THROW(reconstruct(*model_, *test_, s), Error);
}

TEST_F(Experiments, RepairCellsAndAnExactLinearBaseline) {
  MOTIONGEN_REQUIRE_DATA();
  // A clip whose channels move linearly in time: linear interpolation is exact.
  Clip lin = (*test_)[0].clip;
  for (int f = 0; f < lin.frames(); ++f)
    for (int c = 0; c < lin.channels(); ++c) lin.at(f, c) = static_cast<float>(0.1 * f + c);
  RepairExperimentSettings s;
  s.gaps = {10, 40};
  s.joints = {1, 2};
  s.cases = 2;
  const RepairReport r = repair_experiment(*model_, {{nullptr, lin}}, s);
  ASSERT_EQ(r.cells.size(), 4u);
  for (const auto& c : r.cells) {
    EXPECT_EQ(c.cases, 2);
    EXPECT_NEAR(c.linear, 0.0, 1e-3) << "gap " << c.gap;
    EXPECT_TRUE(std::isfinite(c.model));
  }
  // Real data: every method has an error, and a gap longer than the clip is skipped.
  s.gaps = {30, 100000};
  const RepairReport real = repair_experiment(*model_, *test_, s);
  EXPECT_GT(real.cells[0].cases, 0);
  EXPECT_GT(real.cells[0].linear, 0);
  EXPECT_EQ(real.cells[2].cases, 0);
  EXPECT_TRUE(std::isnan(real.cells[2].model));
  s.gaps = {};
  EXPECT_THROW(repair_experiment(*model_, *test_, s), Error);
}

TEST_F(Experiments, SeamsEaseFromThePreviousVelocity) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip seed = frame_range((*test_)[0].clip, 0, 120);
  const Clip raw = generator::generate_sequence(seed, {{model_, 60}}, 0);
  const Clip eased = generator::generate_sequence(seed, {{model_, 60}}, 24);
  ASSERT_EQ(eased.frames(), 180);
  const int c = seed.find_channel("lfemur.rx");
  for (int f = 0; f < 120; ++f) EXPECT_EQ(eased.at(f, c), seed.at(f, c));  // the seed is never changed
  const double v = seed.at(119, c) - seed.at(118, c);
  for (int i = 0; i < 24; ++i) {
    const double t = (i + 1) / 25.0, w = t * t * (3 - 2 * t);
    EXPECT_NEAR(eased.at(120 + i, c), (1 - w) * (seed.at(119, c) + (i + 1) * v) + w * raw.at(120 + i, c), 1e-3);
  }
  for (int f = 144; f < 180; ++f) EXPECT_EQ(eased.at(f, c), raw.at(f, c));
  EXPECT_THROW(generator::generate_sequence(seed, {{model_, 10}}, -1), Error);
}

TEST(PoseSpeed, WrapsWholeTurns) {
  MOTIONGEN_REQUIRE_DATA();
  const auto sk = load_asf(test::data_path("cmu/35/35.asf"));
  Clip c = Clip::zeros(sk, 120, 3);
  const int ch = c.find_channel("rradius.rx");
  c.at(0, ch) = 179;
  c.at(1, ch) = -179;  // 2 degrees across the wrap, not 358
  c.at(2, ch) = -176;
  const auto v = pose_speed(c);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(v[0], 2.0, 1e-4);
  EXPECT_NEAR(v[1], 3.0, 1e-4);
}

TEST_F(Experiments, TransitionsReportEverySeam) {
  MOTIONGEN_REQUIRE_DATA();
  const generator::Bank& bank = *bank_;
  TransitionSettings s;
  s.styles = {"walk", "run"};
  s.frames = 40;
  s.seed_frames = 120;
  const Manifest& m = test::manifest();
  std::vector<DatasetClip> real;
  for (const auto& row : m.rows)
    if (row.path == "cmu/35/35_01.amc" || row.path == "cmu/35/35_02.amc" || row.path == "cmu/09/09_01.amc") {
      const auto sk = load_asf(test::data_path(row.skeleton));
      real.push_back({&row, load_amc(test::data_path(row.path), sk)});
    }
  ASSERT_EQ(real.size(), 3u);
  std::vector<DatasetClip> seeds;
  for (const auto& c : real)
    if (c.row->style == "walk") seeds.push_back(c);
  ASSERT_EQ(seeds.size(), 2u);
  const TransitionReport r = transition_experiment(bank, seeds, real, s);
  ASSERT_EQ(r.cases.size(), 2u);
  for (const auto& c : r.cases) {
    ASSERT_EQ(c.seam_peaks.size(), 2u);
    for (double p : c.seam_peaks) EXPECT_TRUE(std::isfinite(p) && p > 0);
    EXPECT_TRUE(std::isfinite(c.naive_peak));
  }
  EXPECT_GT(r.real_p99, 0);
  EXPECT_GE(r.seams_within, 0);
  EXPECT_LE(r.seams_within, 1);
  s.styles = {"walk", "sneak"};
  EXPECT_THROW(transition_experiment(bank, real, real, s), Error);
}

}  // namespace
}  // namespace motiongen::eval
