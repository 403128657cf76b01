// Generator model files written by older motiongen versions
// (tests/fixtures/models/, README.md there says which commit wrote each and
// how) load with today's reader and generate what the old code generated:
// `generate` output for the AMC models, predict_series for the CMU-Mocap
// benchmark model.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mocap/temp_dir.h"
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/container.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"
#include "support/model_files.h"

namespace motiongen::generator {
namespace {

const std::string kFixtures = std::string(MOTIONGEN_SOURCE_DIR) + "/tests/fixtures";
constexpr int kSeedFrames = 60, kFrames = 24;  // the old `generate --seed-frames 60 --frames 24`

std::string models(const std::string& name) { return kFixtures + "/models/" + name; }

// Generated values are float32 GRU outputs fed back frame after frame (the
// inference path's summation order may differ between builds): equal to
// 1e-3 absolute (degrees, or ASF length units for root translation) plus
// 1e-4 relative.
constexpr double kAbs = 1e-3, kRel = 1e-4;

Clip load_clip(const std::string& path) {
  LoadOptions opt;
  opt.asf = kFixtures + "/clips/synthetic.asf";
  return load_motion(path, opt);
}

struct AmcFixture {
  const char* model;
  const char* expected;  // the old build's `generate` output: the seed frames, then the new ones
  bool has_scale_keys;   // uniform_scale and zero_init_output in the file (written as false)
  RootFrame root;        // heading: the file holds root, tempo, mirror, heading_seconds, reference_ranges
};

// A generator model file's document, as the file holds it.
nlohmann::json file_document(const std::string& path) {
  return nlohmann::json::from_cbor(read_container(path, {"MOTIONGEN-GEN\n\0\0", 1, "generator model"}));
}
nlohmann::json file_settings(const std::string& path) { return file_document(path).at("settings"); }
bool file_contains(const std::string& path, const char* key) { return file_document(path).contains(key); }

const AmcFixture kAmcFixtures[] = {
    {"gen_v1_32a94a0.gen", "gen_v1_32a94a0.generate.amc", false, RootFrame::world},
    {"gen_v1_57e4a95.gen", "gen_v1_57e4a95.generate.amc", true, RootFrame::world},
    {"gen_v1_ce50f08.gen", "gen_v1_ce50f08.generate.amc", true, RootFrame::heading},
};

TEST(ModelFixtures, OldFilesGenerateWhatTheyDid) {
  const Clip full = load_clip(kFixtures + "/clips/swing_01.amc");
  ASSERT_GE(full.frames(), kSeedFrames);
  const Clip seed(full.skeleton(), full.channel_names(), full.fps(),
                  std::vector<float>(full.row(0), full.row(kSeedFrames)), full.angle_unit());
  for (const AmcFixture& f : kAmcFixtures) {
    SCOPED_TRACE(f.model);
    const Model model = Model::load(models(f.model));
    EXPECT_EQ(model.style(), "swing");
    const Settings& s = model.settings();
    const nlohmann::json held = file_settings(models(f.model));
    EXPECT_EQ(held.contains("uniform_scale"), f.has_scale_keys);
    EXPECT_EQ(held.contains("zero_init_output"), f.has_scale_keys);
    const bool heading_keys = f.root == RootFrame::heading;
    EXPECT_EQ(held.contains("root"), heading_keys);
    EXPECT_EQ(held.contains("heading_seconds"), heading_keys);
    EXPECT_EQ(file_contains(models(f.model), "reference_ranges"), heading_keys);
    EXPECT_FALSE(held.contains("ema"));  // every file here was written before --ema
    EXPECT_FALSE(s.uniform_scale);
    EXPECT_FALSE(s.zero_init_output);
    EXPECT_EQ(s.root, f.root);
    EXPECT_EQ(s.tempo, std::vector<double>{1.0});
    EXPECT_FALSE(s.mirror);
    EXPECT_EQ(s.heading_seconds, 1.0);
    EXPECT_EQ(s.ema, 0.0);
    const Clip want = load_clip(models(f.expected));
    const Clip got = generate_sequence(seed, {{&model, kFrames}});
    ASSERT_EQ(got.channel_names(), want.channel_names());
    ASSERT_EQ(got.frames(), kSeedFrames + kFrames);
    ASSERT_EQ(want.frames(), kSeedFrames + kFrames);
    double worst = 0;
    for (int t = 0; t < got.frames(); ++t)
      for (int c = 0; c < got.channels(); ++c) {
        const double g = got.at(t, c), w = want.at(t, c);
        worst = std::max(worst, std::abs(g - w));
        ASSERT_NEAR(g, w, kAbs + kRel * std::abs(w)) << "frame " << t << " " << got.channel_names()[c];
      }
    RecordProperty(std::string(f.model) + "_max_abs_diff", std::to_string(worst));
  }
}

// The benchmark model's input window, the same formula as the driver that
// recorded the old answers (README.md): 50 frames x F feature values.
std::vector<float> benchmark_window(int frames, int features) {
  std::vector<float> w(static_cast<std::size_t>(frames) * static_cast<std::size_t>(features));
  for (int t = 0; t < frames; ++t)
    for (int k = 0; k < features; ++k)
      w[static_cast<std::size_t>(t * features + k)] = static_cast<float>(0.3 * std::sin(0.2 * t + k));
  return w;
}

TEST(ModelFixtures, BenchmarkModelPredictsWhatItDid) {
  const Model model = Model::load(models("cmu_mocap_57e4a95.gen"));
  EXPECT_EQ(model.style(), "cmu-mocap");
  EXPECT_TRUE(model.settings().uniform_scale);  // the benchmark's defaults, held by the file
  EXPECT_TRUE(model.settings().zero_init_output);
  EXPECT_FALSE(file_settings(models("cmu_mocap_57e4a95.gen")).contains("root"));
  std::ifstream in(models("cmu_mocap_57e4a95.predict.json"));
  ASSERT_TRUE(in);
  const nlohmann::json want = nlohmann::json::parse(in);
  const auto names = want.at("features").get<std::vector<std::string>>();
  EXPECT_EQ(model.feature_names(), names);
  const int frames = want.at("frames").get<int>(), steps = want.at("steps").get<int>();
  const int F = static_cast<int>(names.size());
  const std::vector<float> w = benchmark_window(frames, F);
  const std::vector<float> p = model.predict_series(w.data(), frames, steps, want.at("clamp_margin").get<float>());
  const auto expected = want.at("prediction").get<std::vector<float>>();
  ASSERT_EQ(p.size(), expected.size());
  ASSERT_EQ(p.size(), static_cast<std::size_t>(steps * F));
  for (std::size_t i = 0; i < p.size(); ++i)
    ASSERT_NEAR(p[i], expected[i], kAbs + kRel * std::abs(expected[i])) << "value " << i;
}

TEST(ModelFixtures, NewerVersionIsRefusedNamingTheFile) {
  // A checked-in file with its version field set one past what this build
  // reads (CRC recomputed, so only the version is wrong).
  std::string bytes = read_file(models("gen_v1_57e4a95.gen"));
  ASSERT_GT(bytes.size(), 32u);
  bytes = test::with_container_version(bytes, 3);
  test::TempDir dir;
  const std::string path = dir.write("future.gen", bytes);
  try {
    Model::load(path);
    ADD_FAILURE() << "a version-3 file loaded";
  } catch (const Error& e) {
    EXPECT_NE(e.reason().find("version 3 is not supported"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace motiongen::generator
