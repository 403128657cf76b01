// The recognizer job and its files: every method kind scores the same after
// a save and a load; damaged and inconsistent files are refused naming the
// file; the candidate table names the chosen one.
#include "motiongen/recognition/recognizer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "discriminator/test_clips.h"
#include "mocap/cbor.h"
#include "motiongen/discriminator/model_io.h"
#include "motiongen/mocap/container.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"

namespace motiongen::recognition {
namespace {

const ContainerKind kRecognizerFile{"MOTIONGEN-RECOG\n", 1, "recognizer model"};

class RecognizerFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    MOTIONGEN_REQUIRE_DATA();
    dir_ = std::filesystem::temp_directory_path() / ("mg_recognizer_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    sk_ = discriminator::cmu_skeleton();
    std::mt19937 rng(5);
    train_ = discriminator::slow_and_fast(sk_, 8, rng);
    for (int k = 0; k < 2; ++k) {
      probes_.push_back(discriminator::synthetic(sk_, 120, 30, rng));
      probes_.push_back(discriminator::synthetic(sk_, 40, 30, rng));
    }
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static MethodSpec spec_of(MethodKind kind) {
    MethodSpec s;
    s.kind = kind;
    s.settings.templates_per_style = 1;
    s.settings.calibration_folds = 2;
    s.minirocket.features = 840;
    return s;
  }
  Recognizer train(const std::vector<MethodSpec>& candidates) const {
    RecognizerSettings settings;
    settings.candidates = candidates;
    settings.trial_folds = 2;
    return train_recognizer(train_, styles_, settings);
  }

  std::filesystem::path dir_;
  std::shared_ptr<const Skeleton> sk_;
  std::vector<discriminator::TrainingClip> train_;
  std::vector<Clip> probes_;
  const std::vector<std::string> styles_{"slow", "fast"};
};

TEST_F(RecognizerFiles, EveryKindScoresTheSameAfterSaveAndLoad) {
  std::vector<MethodSpec> specs;
  for (MethodKind k : {MethodKind::paper, MethodKind::voter, MethodKind::knn_dtw, MethodKind::minirocket})
    specs.push_back(spec_of(k));
  MethodSpec mirrored = spec_of(MethodKind::minirocket);
  mirrored.mirror = true;
  mirrored.resample_frames = 60;
  specs.push_back(mirrored);
  MethodSpec ensemble = spec_of(MethodKind::ensemble);
  ensemble.members = {spec_of(MethodKind::voter), spec_of(MethodKind::knn_dtw)};
  specs.push_back(ensemble);
  for (const MethodSpec& spec : specs) {
    const Recognizer r = train({spec});
    ASSERT_EQ(r.candidates.size(), 1u);
    EXPECT_EQ(r.chosen, 0);
    EXPECT_EQ(r.clips_per_style, (std::vector<int>{8, 8}));
    ASSERT_TRUE(r.skeleton);
    const std::string path = (dir_ / "r.recog").string();
    save_recognizer(r, path);
    EXPECT_TRUE(is_recognizer_file(path));
    EXPECT_FALSE(discriminator::is_model_file(path));
    const Recognizer back = load_recognizer(path, 2);
    EXPECT_EQ(back.method->spec().label(), spec.label());
    EXPECT_EQ(back.styles(), styles_);
    EXPECT_EQ(back.limits.limit, r.limits.limit);
    EXPECT_EQ(back.limits.basis, r.limits.basis);
    EXPECT_EQ(back.folds_rule, r.folds_rule);
    EXPECT_EQ(back.candidates[0].label, r.candidates[0].label);
    EXPECT_EQ(back.candidates[0].accuracy, r.candidates[0].accuracy);
    ASSERT_TRUE(back.skeleton);
    EXPECT_EQ(back.skeleton->bones().size(), r.skeleton->bones().size());
    for (std::size_t i = 0; i < probes_.size(); ++i) {
      const RecognizerResult a = r.recognize(probes_[i]), b = back.recognize(probes_[i]);
      EXPECT_EQ(a.scores.score, b.scores.score) << spec.label();
      EXPECT_EQ(a.accepted, b.accepted);
      EXPECT_EQ(a.style, styles_[i % 2]) << spec.label();
    }
  }
}

TEST_F(RecognizerFiles, TheTableNamesTheCandidateRightMostOften) {
  // The paper's vote share cannot accept anything here (crucial DOF), but
  // names the styles; every candidate is scored and the best accuracy wins.
  const Recognizer r = train({spec_of(MethodKind::paper), spec_of(MethodKind::knn_dtw)});
  ASSERT_EQ(r.candidates.size(), 2u);
  for (const auto& c : r.candidates) EXPECT_TRUE(c.error.empty()) << c.error;
  const auto& won = r.candidates[static_cast<std::size_t>(r.chosen)];
  for (const auto& c : r.candidates) EXPECT_GE(won.accuracy, c.accuracy);
  EXPECT_EQ(r.method->spec().label(), won.label);
  EXPECT_NE(r.folds_rule.find("trial"), std::string::npos);
}

TEST_F(RecognizerFiles, DamagedOrInconsistentFilesAreRefusedNamingTheFile) {
  const Recognizer r = train({spec_of(MethodKind::minirocket)});
  const std::string path = (dir_ / "r.recog").string();
  save_recognizer(r, path);
  std::string bytes = read_file(path);
  const auto refused = [&](const std::string& content, const std::string& why) {
    const std::string bad = (dir_ / "bad.recog").string();
    write_file_atomic(bad, content);
    try {
      load_recognizer(bad);
      ADD_FAILURE() << "loaded: " << why;
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), bad) << why;
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x20;
  refused(flipped, "checksum");
  refused(bytes.substr(0, bytes.size() - 7), "truncated");
  // A discriminator model is another kind of file.
  discriminator::Model m = discriminator::train(train_, styles_, spec_of(MethodKind::voter).settings);
  refused(discriminator::to_bytes(m), "wrong magic");
  // Sizes that disagree, behind a valid checksum.
  nlohmann::json j = cbor_document(parse_container(bytes, path, kRecognizerFile));
  j["method"]["state"]["ridge"]["classes"] = 3;
  std::vector<std::uint8_t> cbor = nlohmann::json::to_cbor(j);
  refused(container_bytes(kRecognizerFile, std::string(cbor.begin(), cbor.end())), "inconsistent MiniRocket");
  j = cbor_document(parse_container(bytes, path, kRecognizerFile));
  j["limits"]["limit"].erase(0);
  cbor = nlohmann::json::to_cbor(j);
  refused(container_bytes(kRecognizerFile, std::string(cbor.begin(), cbor.end())), "inconsistent recognizer");
}

TEST(RecognizerSettingsTest, RejectsAnUnknownGridAndBadTargets) {
  RecognizerSettings s;
  EXPECT_NO_THROW(s.validate());
  s.grid = "huge";
  EXPECT_THROW(s.validate(), Error);
  s.grid = "quick";
  s.target_false_reject = 1.5;
  EXPECT_THROW(s.validate(), Error);
}

}  // namespace
}  // namespace motiongen::recognition
