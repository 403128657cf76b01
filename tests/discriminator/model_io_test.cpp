#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "motiongen/discriminator/discriminator.h"
#include "motiongen/mocap/container.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "test_clips.h"

namespace motiongen::discriminator {
namespace {

TEST_F(RealData, ModelFileRoundTripAndCorruption) {
  MOTIONGEN_REQUIRE_DATA();
  const std::vector<TrainingClip> training = actor("bd");
  Settings s;
  s.calibration_folds = 2;
  s.root_motion = true;  // two more channels, kept by the file
  const Model a = discriminator::train(training, {"squat", "hop", "rotate", "grab"}, s);
  ASSERT_GE(a.channels.size(), 2u);
  EXPECT_EQ(a.channels[a.channels.size() - 2], "root_motion.speed");
  EXPECT_EQ(a.channels.back(), "root_motion.vy");
  const std::string path = ::testing::TempDir() + "/model.disc";
  save(a, path);
  const Model b = load(path);
  EXPECT_EQ(a.styles, b.styles);
  EXPECT_EQ(a.channels, b.channels);
  EXPECT_EQ(a.templates, b.templates);
  EXPECT_EQ(a.crucial_channels, b.crucial_channels);
  EXPECT_EQ(a.template_style, b.template_style);
  EXPECT_DOUBLE_EQ(a.novelty_limit, b.novelty_limit);
  EXPECT_GT(a.novelty_limit, 0.0);
  EXPECT_TRUE(b.settings.root_motion);
  EXPECT_EQ(a.settings.short_crop, b.settings.short_crop);
  EXPECT_NE(a.settings.short_crop, Settings::kAutoShortCrop);  // files hold what was chosen
  EXPECT_EQ(a.diagnostics.short_clips, b.diagnostics.short_clips);
  EXPECT_EQ(a.diagnostics.oof_correct, b.diagnostics.oof_correct);
  const Recognition ra = recognize(a, training[0].clip), rb = recognize(b, training[0].clip);
  EXPECT_EQ(ra.votes, rb.votes);

  std::string bytes = read_file(path);
  auto expect_error = [&](const std::string& data, const char* what) {
    write_file_atomic(path + ".bad", data);
    try {
      load(path + ".bad");
      ADD_FAILURE() << "no error for " << what;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_EQ(e.file(), path + ".bad");
    }
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x20;
  expect_error(flipped, "checksum mismatch");
  expect_error(bytes.substr(0, bytes.size() - 10), "truncated");
  expect_error(bytes.substr(0, 20), "truncated");
  expect_error("hello world, not a model at all", "wrong magic");
  std::string newer = bytes;
  newer[16] = 9;
  expect_error(newer, "version 9 is not supported");
  expect_error("", "wrong magic");
  // A version-2 file with a novelty limit that is not finite and positive is refused.
  // (Version-1 files: tests/discriminator/model_fixtures_test.cpp, on a file the old code wrote.)
  const ContainerKind v2{"MOTIONGEN-DISC\n\0", 2, "discriminator model"};
  nlohmann::json j2 = nlohmann::json::from_cbor(read_container(path, v2));
  j2["novelty_limit"] = 0.0;
  const std::vector<std::uint8_t> bad = nlohmann::json::to_cbor(j2);
  write_container(path, v2, std::string(bad.begin(), bad.end()));
  EXPECT_THROW(load(path), Error);
}

const std::string kSource = MOTIONGEN_SOURCE_DIR;

// Fuzzing inputs: a template value that is not finite, a float window.
TEST(ModelFile, HostileFilesAreErrorsNamingTheFile) {
  for (const char* name : {"nan_template.disc", "float_window.disc"}) {
    const std::string path = kSource + "/tests/fixtures/fuzz/discriminator_model/" + name;
    try {
      load(path);
      ADD_FAILURE() << name << " loaded";
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), path) << e.what();
    }
  }
}

TEST(ModelFile, DeeplyNestedFileIsAnErrorNotAStackOverflow) {
  const std::string path = ::testing::TempDir() + "/deep.disc";
  write_container(path, {"MOTIONGEN-DISC\n\0", 2, "discriminator model"}, std::string(1000000, '\x81') + '\0');
  EXPECT_THROW(load(path), Error);
}

TEST(ModelFile, VersionOneModelIsNotSavedAgain) {
  const Model m = load(kSource + "/fuzz/corpus/discriminator_model/disc_v1.disc");
  ASSERT_TRUE(m.legacy_rule);
  const std::string path = ::testing::TempDir() + "/again.disc";
  EXPECT_THROW(save(m, path), Error);
  const Model v2 = load(kSource + "/fuzz/corpus/discriminator_model/disc_v2_sets.disc");
  save(v2, path);
  EXPECT_EQ(load(path).templates, v2.templates);
}

}  // namespace
}  // namespace motiongen::discriminator
