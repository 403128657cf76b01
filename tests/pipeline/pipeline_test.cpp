#include "motiongen/pipeline/pipeline.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/error.h"
#include "motiongen/recognition/recognizer.h"
#include "support/test_data.h"

namespace motiongen::pipeline {
namespace {

namespace fs = std::filesystem;

// A small discriminator (CMU walk vs run) and a bank of one tiny walk generator.
class TinyPipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!test::have_data()) return;
    // One folder per process: ctest runs the tests of this suite side by side.
    dir_ = (fs::temp_directory_path() / ("motiongen_pipeline_test_" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_ + "/bank");
    const Manifest& m = test::manifest();
    DatasetFilter filter;
    filter.dataset = "CMU";
    filter.styles = {"walk", "run"};
    filter.subjects = {"35", "09"};
    std::vector<discriminator::TrainingClip> clips;
    std::vector<generator::TrainingClip> walks;
    for (auto& c : load_dataset(m, m.root, filter)) {
      clips.push_back({c.row->path, c.row->subject, c.row->style, c.clip});
      if (c.row->style == "walk") walks.push_back({trial_id(*c.row), std::move(c.clip)});
    }
    discriminator::Settings disc;
    disc.window = 120;
    disc.stride = 60;
    disc.calibration_folds = 2;
    disc.threads = 2;
    discriminator::save(discriminator::train(clips, filter.styles, disc), dir_ + "/walk_run.disc");
    recognition::RecognizerSettings rs;  // a recognizer of one candidate (1-NN DTW)
    recognition::MethodSpec knn;
    knn.kind = recognition::MethodKind::knn_dtw;
    knn.settings = disc;
    rs.candidates = {knn};
    rs.trial_folds = 2;
    rs.threads = 2;
    recognition::save_recognizer(recognition::train_recognizer(clips, filter.styles, rs), dir_ + "/walk_run.recog");
    generator::Settings gen;
    gen.layers = 1;
    gen.hidden = 8;
    gen.epochs = 1;
    gen.threads = 1;
    generator::train(walks, "walk", gen).save(dir_ + "/bank/walk.gen");
  }
  static void TearDownTestSuite() {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  static PipelineSettings settings(const std::string& style = "") {
    PipelineSettings s;
    s.clip = test::data_path("cmu/35/35_01.amc");
    s.discriminator = dir_ + "/walk_run.disc";
    s.bank = dir_ + "/bank";
    s.frames = 60;
    s.style = style;
    return s;
  }
  static std::string dir_;
};
std::string TinyPipeline::dir_;

TEST(PipelineSettings, NeedsFramesToGenerate) {
  PipelineSettings s;
  EXPECT_THROW(s.validate(), Error);
  s.frames = 10;
  EXPECT_NO_THROW(s.validate());
  s.threads = 0;
  EXPECT_THROW(s.validate(), Error);
}

TEST_F(TinyPipeline, ContinuesTheClipInTheForcedStyle) {
  MOTIONGEN_REQUIRE_DATA();
  const PipelineResult r = run_pipeline(settings("walk"));
  EXPECT_EQ(r.style_generated, "walk");
  EXPECT_EQ(r.frames_generated(), 60);
  EXPECT_EQ(r.output.frames(), r.input.frames() + 60);
  EXPECT_EQ(r.styles, (std::vector<std::string>{"walk", "run"}));
  const nlohmann::json line = nlohmann::json::parse(result_json(r, "out.amc"));
  EXPECT_EQ(line["forced_style"], "walk");
  EXPECT_EQ(line["frames_written"], r.output.frames());
  EXPECT_EQ(line["output"], "out.amc");
  EXPECT_EQ(line["rule"], "calibrated");
  const nlohmann::json record = nlohmann::json::parse(result_json(r, "out.amc", true));
  EXPECT_EQ(record["style"], "walk");
}

TEST_F(TinyPipeline, RecognisedStyleDecidesWithoutForcing) {
  MOTIONGEN_REQUIRE_DATA();
  const PipelineResult r = run_pipeline(settings());
  EXPECT_TRUE(r.forced_style.empty());
  if (r.accepted) {
    EXPECT_EQ(r.style_generated, r.nearest_style);
  } else {
    EXPECT_TRUE(r.style_generated.empty());
    EXPECT_EQ(r.frames_generated(), 0);
    const nlohmann::json line = nlohmann::json::parse(result_json(r, "out.amc"));
    EXPECT_TRUE(line["output"].is_null());
    EXPECT_TRUE(line["style"].is_null());
  }
}

TEST_F(TinyPipeline, ARecognizerNamesTheStyleByItsScoresAndLimits) {
  MOTIONGEN_REQUIRE_DATA();
  PipelineSettings s = settings();
  s.discriminator = dir_ + "/walk_run.recog";
  const PipelineResult r = run_pipeline(s);
  EXPECT_EQ(r.nearest_style, "walk");  // 35_01 is a walk (its own trial is among the references)
  EXPECT_EQ(r.method.rfind("knn_dtw", 0), 0u) << r.method;
  ASSERT_EQ(r.scores.size(), 2u);
  EXPECT_GT(r.scores[0], r.scores[1]);
  EXPECT_EQ(r.accepted, r.scores[0] >= r.limit);
  EXPECT_EQ(r.style_generated, r.accepted ? "walk" : "");
  const nlohmann::json line = nlohmann::json::parse(result_json(r, "out.amc"));
  EXPECT_FALSE(line.contains("votes"));
  EXPECT_FALSE(line.contains("rule"));
  EXPECT_EQ(line["method"], r.method);
  EXPECT_EQ(line["scores"].size(), 2u);
  s.rule_given = true;  // a rule is the discriminator model's, not a recognizer's
  EXPECT_THROW(run_pipeline(s), Error);
}

TEST_F(TinyPipeline, StyleMissingFromTheBankIsAnError) {
  MOTIONGEN_REQUIRE_DATA();
  try {
    run_pipeline(settings("run"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no generator of style 'run' in the bank (it has: walk)"), std::string::npos)
        << e.what();
  }
}

TEST_F(TinyPipeline, SeedFramesBeyondTheClipAreAnError) {
  MOTIONGEN_REQUIRE_DATA();
  EXPECT_EQ(load_amc_clip(test::data_path("cmu/35/35_01.amc"), "", 100).frames(), 100);
  EXPECT_THROW(load_amc_clip(test::data_path("cmu/35/35_01.amc"), "", 100000), Error);
}

}  // namespace
}  // namespace motiongen::pipeline
