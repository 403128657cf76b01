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
}

TEST_F(RealData, VersionOneModelFilesStillLoad) {
  MOTIONGEN_REQUIRE_DATA();
  // A file written before template sets (container version 1: one template
  // per style, agreement and per-style distance limits) loads and recognises
  // with its own rule.
  const std::vector<TrainingClip> training = actor("bd");
  Settings s;
  s.calibration_folds = 2;
  s.templates_per_style = 1;  // version 1 had one template per style
  s.short_crop = 0;           // and whole short clips
  const Model a = discriminator::train(training, {"squat", "hop", "rotate", "grab"}, s);
  const std::string path = ::testing::TempDir() + "/model_v2_to_v1.disc";
  save(a, path);
  const ContainerKind v1{"MOTIONGEN-DISC\n\0", 1, "discriminator model"};
  const ContainerKind v2{"MOTIONGEN-DISC\n\0", 2, "discriminator model"};
  const std::string payload = read_container(path, v2);
  nlohmann::json j = nlohmann::json::from_cbor(payload);
  j.erase("template_style");
  j.erase("novelty_limit");
  j["settings"].erase("templates_per_style");
  j["settings"].erase("short_crop");   // files before the setting: whole short clips
  j["settings"].erase("root_motion");  // and rotational features only
  auto write_v1 = [&](double agreement, double distance) {
    j["agreement_threshold"] = agreement;
    j["distance_limit"] = std::vector<double>(a.styles.size(), distance);
    const std::vector<std::uint8_t> cbor = nlohmann::json::to_cbor(j);
    write_container(path, v1, std::string(cbor.begin(), cbor.end()));
    return load(path);
  };
  // Both of the old limits decide: neither binds -> accepted; either binds -> rejected.
  const Model open = write_v1(0.0, 1e9);
  EXPECT_TRUE(open.legacy_rule);
  EXPECT_EQ(open.settings.short_crop, 0);
  EXPECT_FALSE(open.settings.root_motion);
  EXPECT_EQ(open.template_style, (std::vector<int>{0, 1, 2, 3}));
  const Recognition r = recognize(open, training[0].clip);
  EXPECT_EQ(r.votes, recognize(a, training[0].clip).votes);
  EXPECT_TRUE(r.accepted_calibrated);
  EXPECT_FALSE(recognize(write_v1(2.0, 1e9), training[0].clip).accepted_calibrated);   // more than every vote
  EXPECT_FALSE(recognize(write_v1(0.0, 1e-9), training[0].clip).accepted_calibrated);  // beyond the distance limit
  const Model b = write_v1(2.0, 1e9);
  EXPECT_DOUBLE_EQ(calibrated_vote_threshold(b, r), 2.0 * static_cast<double>(b.crucial_channels.size()) * r.windows);
  // A version-2 file with a novelty limit that is not finite and positive is refused.
  save(a, path);
  nlohmann::json j2 = nlohmann::json::from_cbor(read_container(path, v2));
  j2["novelty_limit"] = 0.0;
  const std::vector<std::uint8_t> bad = nlohmann::json::to_cbor(j2);
  write_container(path, v2, std::string(bad.begin(), bad.end()));
  EXPECT_THROW(load(path), Error);
}

}  // namespace
}  // namespace motiongen::discriminator
