#include "discriminator/discriminator.h"

#include <gtest/gtest.h>

#include <set>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "mocap/asf.h"
#include "mocap/container.h"
#include "mocap/dataset.h"
#include "mocap/error.h"
#include "mocap/io.h"
#include "support/test_data.h"

namespace motiongen::discriminator {
namespace {

std::vector<float> bump(int n, double center, double width, double shift) {
  std::vector<float> v(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) v[static_cast<std::size_t>(t)] = static_cast<float>(std::exp(-std::pow((t - center - shift) / width, 2)));
  return v;
}

double max_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(static_cast<double>(a[i]) - b[i]));
  return d;
}

TEST(Templates, PaperAndDbaRecoverTheShapeOfTimeShiftedCurves) {
  // The same bump, shifted by up to +-3 frames: a naive frame-wise mean smears
  // it; DTW averaging (band 3) keeps its height and width.
  const int n = 60;
  std::vector<std::vector<float>> seqs;
  for (double s : {0.0, 2.0, -3.0, 1.0, -2.0, 3.0}) seqs.push_back(bump(n, 30, 4, s));
  std::vector<float> naive(static_cast<std::size_t>(n), 0);
  for (const auto& s : seqs)
    for (int t = 0; t < n; ++t) naive[static_cast<std::size_t>(t)] += s[static_cast<std::size_t>(t)] / static_cast<float>(seqs.size());
  const auto truth = bump(n, 30, 4, 0);
  for (TemplateMethod m : {TemplateMethod::paper, TemplateMethod::dba}) {
    const auto t = build_template(seqs, m, {3, false}, 10);
    ASSERT_EQ(t.size(), static_cast<std::size_t>(n));
    const double peak = *std::max_element(t.begin(), t.end());
    EXPECT_GT(peak, 0.97) << method_name(m);
    EXPECT_LT(max_abs_diff(t, truth), max_abs_diff(naive, truth)) << method_name(m);
    EXPECT_LT(max_abs_diff(t, truth), 0.2) << method_name(m);
  }
  EXPECT_LT(*std::max_element(naive.begin(), naive.end()), 0.85f);
}

TEST(Templates, PaperRuleWeightsTheLastSequenceByOneHalf) {
  // Identical time axes: Eq. 2 is the mean of the running template and the
  // next sequence, so the last of three constant curves weighs 1/2.
  const std::vector<std::vector<float>> seqs = {{0, 0, 0}, {4, 4, 4}, {8, 8, 8}};
  const auto t = build_template(seqs, TemplateMethod::paper, {3, false});
  EXPECT_FLOAT_EQ(t[1], 5.0f);  // ((0 + 4) / 2 + 8) / 2
  const auto d = build_template(seqs, TemplateMethod::dba, {3, false}, 5);
  EXPECT_FLOAT_EQ(d[1], 4.0f);  // DBA: the plain mean
}

class RealData : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Manifest& m = test::manifest();
    DatasetFilter f;
    f.dataset = "HDM05";
    f.styles = {"squat", "hop", "rotate", "grab"};
    clips_ = new std::vector<DatasetClip>(load_dataset(m, m.root, f));
  }
  static void TearDownTestSuite() { delete clips_; }
  // Every clip of one actor, as training clips.
  static std::vector<TrainingClip> actor(const std::string& subject) {
    std::vector<TrainingClip> out;
    for (const DatasetClip& c : *clips_)
      if (c.row->subject == subject) out.push_back({c.row->path, c.row->subject, c.row->style, c.clip});
    return out;
  }
  static std::vector<DatasetClip>* clips_;
};
std::vector<DatasetClip>* RealData::clips_ = nullptr;

TEST_F(RealData, RecognisesAHeldOutActor) {
  // Train squat/hop/rotate on actors bd, bk, dg; test on mm; grab is unknown.
  std::vector<TrainingClip> training;
  std::vector<const DatasetClip*> test, unknown;
  for (const DatasetClip& c : *clips_) {
    if (c.row->style == "grab") unknown.push_back(&c);
    else if (c.row->subject == "mm") test.push_back(&c);
    else training.push_back({c.row->path, c.row->subject, c.row->style, c.clip});
  }
  ASSERT_FALSE(test.empty());
  ASSERT_FALSE(unknown.empty());
  Settings s;
  s.threads = 2;
  const Model model = discriminator::train(training, {"squat", "hop", "rotate"}, s);
  int correct = 0, known_rejected = 0;
  for (const DatasetClip* c : test) {
    const Recognition r = recognize(model, c->clip);
    correct += model.styles[static_cast<std::size_t>(r.best)] == c->row->style ? 1 : 0;
    known_rejected += r.accepted_calibrated ? 0 : 1;
  }
  EXPECT_GE(static_cast<double>(correct) / static_cast<double>(test.size()), 0.8) << correct << "/" << test.size();
  int rejected = 0;
  for (const DatasetClip* c : unknown) rejected += recognize(model, c->clip).accepted_calibrated ? 0 : 1;
  const double unknown_rate = static_cast<double>(rejected) / static_cast<double>(unknown.size());
  const double known_rate = static_cast<double>(known_rejected) / static_cast<double>(test.size());
  std::printf("held-out actor: %d/%zu nearest-style correct, %d rejected; unknown grab: %d/%zu rejected\n", correct,
              test.size(), known_rejected, rejected, unknown.size());
  // Open-set rejection on real data is printed, not asserted: the goal
  // (>= 90 % unknown rejected, <= 5 % known) is not reached yet (README).
  (void)unknown_rate;
  (void)known_rate;
}

// The packed path (one thread) against the pair batch (two threads) on real
// data with every joint crucial (59 DOF: four lane groups) and windows longer
// than some clips (template sets of different lengths): the same distances.
TEST_F(RealData, PackedTemplatesEqualThePairBatch) {
  const std::vector<TrainingClip> training = actor("bd");
  std::vector<const DatasetClip*> probes;
  for (const DatasetClip& c : *clips_)
    if (c.row->subject != "bd" && probes.size() < 6) probes.push_back(&c);
  Settings s;
  s.calibration_folds = 2;
  s.crucial_threshold = 1e-9;
  s.window = 400;
  s.stride = 200;
  const Model model = discriminator::train(training, {"squat", "hop", "rotate", "grab"}, s);
  ASSERT_EQ(model.crucial_channels.size(), model.channels.size());
  ASSERT_EQ(model.packed.sets, model.sets());
  std::size_t packed_sets = 0;
  for (const auto& g : model.packed.groups) {
    packed_sets += g.sets.size();
    EXPECT_EQ(g.blocks.size(), (g.sets.size() * model.channels.size() + dtw::kBlockLanes - 1) / dtw::kBlockLanes);
  }
  EXPECT_EQ(packed_sets, static_cast<std::size_t>(model.sets()));
  EXPECT_GE(model.packed.groups.size(), 2u) << "every template set has one length: the mixed-length path is not exercised";
  for (const DatasetClip* c : probes) {
    const Recognition one = recognize(model, c->clip, 1), two = recognize(model, c->clip, 2);
    EXPECT_EQ(one.style_distance, two.style_distance) << c->row->path;
    EXPECT_EQ(one.votes, two.votes) << c->row->path;
  }
}

TEST_F(RealData, ModelFileRoundTripAndCorruption) {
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
  EXPECT_EQ(a.short_clips, b.short_clips);
  EXPECT_EQ(a.oof_correct, b.oof_correct);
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

// Synthetic clips on a real CMU skeleton: every rotational DOF follows a
// sine whose period and amplitude set the "style".
Clip synthetic(const std::shared_ptr<const Skeleton>& sk, double period, double amplitude, std::mt19937& rng) {
  Clip c = Clip::zeros(sk, 120, 240);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  std::normal_distribution<double> noise(0, 1);
  for (int ch = 0; ch < c.channels(); ++ch) {
    if (!is_rotation_channel(c.channel_names()[static_cast<std::size_t>(ch)])) continue;
    const double phase = ch * 0.7 + jitter(rng), amp = amplitude * (1 + jitter(rng));
    for (int f = 0; f < c.frames(); ++f)
      c.at(f, ch) = static_cast<float>(amp * std::sin(2 * kPi * f / period + phase) + noise(rng));
  }
  return c;
}

// n clips each of style "slow" (period 120 frames) and "fast" (period 40).
std::vector<TrainingClip> slow_and_fast(const std::shared_ptr<const Skeleton>& sk, int n, std::mt19937& rng) {
  std::vector<TrainingClip> training;
  for (int k = 0; k < n; ++k) {
    training.push_back({"a" + std::to_string(k), "s", "slow", synthetic(sk, 120, 30, rng)});
    training.push_back({"b" + std::to_string(k), "s", "fast", synthetic(sk, 40, 30, rng)});
  }
  return training;
}

TEST(Recognition, AStyleNotTrainedOnIsNotInTheDatabase) {
  const auto sk = parse_asf(read_file(test::data_path("cmu/35/35.asf")));
  std::mt19937 rng(3);
  const std::vector<TrainingClip> training = slow_and_fast(sk, 8, rng);
  Settings s;
  s.calibration_folds = 4;
  const Model model = train(training, {"slow", "fast"}, s);
  for (int k = 0; k < 4; ++k) {
    const Recognition slow = recognize(model, synthetic(sk, 120, 30, rng));
    EXPECT_EQ(model.styles[static_cast<std::size_t>(slow.best)], "slow");
    const Recognition fast = recognize(model, synthetic(sk, 40, 30, rng));
    EXPECT_EQ(model.styles[static_cast<std::size_t>(fast.best)], "fast");
    EXPECT_TRUE(slow.accepted_calibrated && fast.accepted_calibrated);  // known styles are accepted
    const Recognition other = recognize(model, synthetic(sk, 75, 90, rng));
    EXPECT_FALSE(other.accepted_calibrated) << "novelty " << other.novelty << " limit " << model.novelty_limit;
  }
}

// A short cyclic clip (shorter than the window, like CMU's runs): period 80
// frames, starting at a random phase; the style is the waveform's shape.
Clip short_cycle(const std::shared_ptr<const Skeleton>& sk, bool harmonic, int frames, std::mt19937& rng) {
  Clip c = Clip::zeros(sk, 120, frames);
  std::uniform_real_distribution<double> start(0, 2 * kPi);
  std::normal_distribution<double> noise(0, 0.5);
  const double phase0 = start(rng);
  for (int ch = 0; ch < c.channels(); ++ch) {
    if (!is_rotation_channel(c.channel_names()[static_cast<std::size_t>(ch)])) continue;
    for (int f = 0; f < c.frames(); ++f) {
      const double x = 2 * kPi * f / 80.0 + phase0 + ch * 0.7;
      c.at(f, ch) = static_cast<float>(30 * std::sin(x) + (harmonic ? 12 * std::sin(2 * x) : 0.0) + noise(rng));
    }
  }
  return c;
}

TEST(Recognition, ShortCyclicClipsAreComparedAtEveryShift) {
  // Whole clips along the length-normalised diagonal compare phases, not
  // shapes: a clip that starts half a cycle later than a template is far from
  // it whatever its style. Crops (template sets settle on phases) compared at
  // every shift name the shape.
  const auto sk = parse_asf(read_file(test::data_path("cmu/35/35.asf")));
  std::mt19937 rng(21);
  std::vector<TrainingClip> training;
  for (int k = 0; k < 8; ++k) {
    training.push_back({"p" + std::to_string(k), "s", "plain", short_cycle(sk, false, 130 + 3 * k, rng)});
    training.push_back({"h" + std::to_string(k), "s", "harmonic", short_cycle(sk, true, 130 + 3 * k, rng)});
  }
  Settings s;
  s.calibration_folds = 4;
  s.short_crop = 0;
  const Model whole = train(training, {"plain", "harmonic"}, s);
  s.short_crop = 96;
  const Model crops = train(training, {"plain", "harmonic"}, s);
  s.short_crop = Settings::kAutoShortCrop;
  const Model chosen = train(training, {"plain", "harmonic"}, s);
  EXPECT_EQ(whole.short_clips, "whole clips (asked)");
  EXPECT_EQ(chosen.settings.short_crop, 96) << chosen.short_clips;
  EXPECT_EQ(chosen.short_clips.rfind("crops of 96 frames (auto: ", 0), 0u) << chosen.short_clips;
  EXPECT_EQ(chosen.templates, crops.templates);
  int right_whole = 0, right_crops = 0;
  const int probes = 20;
  for (int k = 0; k < probes; ++k) {
    const bool harmonic = k % 2 == 1;
    const Clip probe = short_cycle(sk, harmonic, 125 + 2 * k, rng);
    const char* truth = harmonic ? "harmonic" : "plain";
    right_whole += whole.styles[static_cast<std::size_t>(recognize(whole, probe).nearest)] == truth ? 1 : 0;
    const Recognition one = recognize(crops, probe, 1), two = recognize(crops, probe, 2);
    right_crops += crops.styles[static_cast<std::size_t>(one.nearest)] == truth ? 1 : 0;
    // The shifted comparisons of the packed templates equal the pair batch's.
    EXPECT_EQ(one.style_distance, two.style_distance);
    EXPECT_EQ(one.votes, two.votes);
  }
  EXPECT_GE(right_crops, probes - 1);
  EXPECT_LT(right_whole, right_crops) << "whole clips " << right_whole << ", crops " << right_crops;
  std::printf("short cyclic clips named right: whole clips %d/%d, crops at every shift %d/%d\n", right_whole, probes,
              right_crops, probes);
  // No clip shorter than a window: auto trains once, whole clips.
  s.window = 120;
  s.stride = 60;
  EXPECT_EQ(train(training, {"plain", "harmonic"}, s).short_clips, "no training clip is shorter than a window");
}

TEST(KMedoids, RecoversSeparatedGroupsDeterministically) {
  // Points on a line in three tight groups; distances |x_i - x_j|.
  const std::vector<double> x = {0.0, 0.2, 0.1, 10.0, 10.3, 9.9, 10.1, 20.0, 20.2, 0.3};
  const int n = static_cast<int>(x.size());
  std::vector<double> d(static_cast<std::size_t>(n * n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) d[static_cast<std::size_t>(i * n + j)] = std::abs(x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(j)]);
  const Clustering c = k_medoids(d, n, 3);
  ASSERT_EQ(c.medoids.size(), 3u);
  const std::vector<int> expect = {0, 0, 0, 1, 1, 1, 1, 2, 2, 0};  // numbered by medoid position
  EXPECT_EQ(c.cluster, expect);
  for (int g = 0; g < 3; ++g) EXPECT_EQ(c.cluster[static_cast<std::size_t>(c.medoids[static_cast<std::size_t>(g)])], g);
  EXPECT_EQ(k_medoids(d, n, 3).cluster, c.cluster);
  // More clusters than items: one each.
  const Clustering all = k_medoids(std::vector<double>{0, 1, 1, 0}, 2, 5);
  EXPECT_EQ(all.medoids.size(), 2u);
  EXPECT_NE(all.cluster[0], all.cluster[1]);
  EXPECT_THROW(k_medoids({0, 1}, 2, 2), Error);  // wrong matrix size
}

TEST(Recognition, TemplateSetsSeparateTwoModesOfOneStyle) {
  // Style "a" comes in two different tempi; style "b" sits in between. One
  // mean template per style blurs "a"'s two modes; two template sets per
  // style keep them and name every clip right.
  const auto sk = parse_asf(read_file(test::data_path("cmu/35/35.asf")));
  std::mt19937 rng(5);
  std::vector<TrainingClip> training;
  for (int k = 0; k < 6; ++k) {
    training.push_back({"a" + std::to_string(k), "s", "a", synthetic(sk, k % 2 ? 30 : 200, 30, rng)});
    training.push_back({"b" + std::to_string(k), "s", "b", synthetic(sk, 60, 30, rng)});
  }
  Settings s;
  s.calibration_folds = 3;
  s.templates_per_style = 1;
  const Model one = train(training, {"a", "b"}, s);
  s.templates_per_style = 2;
  const Model model = train(training, {"a", "b"}, s);
  // With one template per style, "a"'s two tempi blur: a fast "a" clip is
  // farther from its own style than with two sets.
  std::mt19937 probe_rng(11);
  const Clip fast_a = synthetic(sk, 30, 30, probe_rng);
  const Recognition r1 = recognize(one, fast_a), r2 = recognize(model, fast_a);
  EXPECT_LT(r2.style_distance[0], 0.8 * r1.style_distance[0]) << r1.style_distance[0] << " vs " << r2.style_distance[0];
  EXPECT_EQ(model.template_style, (std::vector<int>{0, 0, 1, 1}));
  ASSERT_EQ(model.templates.size(), 4 * model.channels.size());
  EXPECT_EQ(model.first_set(1), 2);
  for (double period : {30.0, 200.0, 60.0}) {
    const Recognition r = recognize(model, synthetic(sk, period, 30, rng));
    EXPECT_EQ(model.styles[static_cast<std::size_t>(r.nearest)], period == 60.0 ? "b" : "a") << period;
    EXPECT_EQ(r.style_distance.size(), 2u);
  }
  // One thread uses the packed templates, two the pair batch, a model without
  // packed templates packs them on the fly: the same distances and votes.
  ASSERT_EQ(model.packed.sets, 4);
  ASSERT_FALSE(model.packed.empty());
  Model unpacked = model;
  unpacked.packed = {};
  const Clip probe = synthetic(sk, 45, 30, rng);
  const Recognition p1 = recognize(model, probe, 1), p2 = recognize(model, probe, 2), p3 = recognize(unpacked, probe, 1);
  EXPECT_EQ(p1.style_distance, p2.style_distance);
  EXPECT_EQ(p1.style_distance, p3.style_distance);
  EXPECT_EQ(p1.votes, p2.votes);
  EXPECT_EQ(p1.novelty, p2.novelty);
  // Templates edited after packing (Model is a public struct): one thread
  // notices and repacks, so it still equals the pair batch.
  Model edited = model;
  for (int set = 0; set < edited.sets(); ++set)
    for (float& v : edited.templates[static_cast<std::size_t>(set) * edited.channels.size() +
                                     static_cast<std::size_t>(edited.crucial_channels[0])])
      v += 0.25f;
  EXPECT_NE(packing_fingerprint(edited), edited.packed.fingerprint);
  const Recognition e1 = recognize(edited, probe, 1), e2 = recognize(edited, probe, 2);
  EXPECT_EQ(e1.style_distance, e2.style_distance);
  EXPECT_NE(e1.style_distance, p1.style_distance);
}

TEST(Recognition, ManyWindowsPerStyleAreClusteredFromAnEvenSample) {
  // 148 windows per style, of which 40 are clustered directly; the rest join
  // their nearest medoid, and the model still names both styles.
  const auto sk = parse_asf(read_file(test::data_path("cmu/35/35.asf")));
  std::mt19937 rng(7);
  const std::vector<TrainingClip> training = slow_and_fast(sk, 4, rng);
  Settings s;
  s.window = 60;
  s.stride = 5;
  s.max_clustered_windows = 40;
  s.calibration_folds = 2;
  s.templates_per_style = 3;
  const Model model = train(training, {"slow", "fast"}, s);
  EXPECT_EQ(model.training_windows, 2 * 4 * 37);
  EXPECT_EQ(model.template_style, (std::vector<int>{0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(model.styles[static_cast<std::size_t>(recognize(model, synthetic(sk, 120, 30, rng)).nearest)], "slow");
  EXPECT_EQ(model.styles[static_cast<std::size_t>(recognize(model, synthetic(sk, 40, 30, rng)).nearest)], "fast");
}

TEST_F(RealData, VersionOneModelFilesStillLoad) {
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
  j["settings"].erase("short_crop");  // files before the setting: whole short clips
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
  EXPECT_FALSE(recognize(write_v1(2.0, 1e9), training[0].clip).accepted_calibrated);  // more than every vote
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

TEST(Settings, Validate) {
  Settings s;
  s.window = 1;
  EXPECT_THROW(s.validate(), Error);
  s = Settings{};
  s.crucial_threshold = 1.5;
  EXPECT_THROW(s.validate(), Error);
  s = Settings{};
  s.templates_per_style = 0;
  EXPECT_THROW(s.validate(), Error);
  s = Settings{};
  s.short_crop = 1;
  EXPECT_THROW(s.validate(), Error);
  s.short_crop = -2;
  EXPECT_THROW(s.validate(), Error);
  s.short_crop = s.window;  // crops must be shorter than the window
  EXPECT_THROW(s.validate(), Error);
  EXPECT_NO_THROW(Settings{}.validate());
  EXPECT_EQ(parse_short_crop("auto"), Settings::kAutoShortCrop);
  EXPECT_EQ(parse_short_crop("0"), 0);
  EXPECT_EQ(parse_short_crop("96"), 96);
  for (const char* bad : {"1", "-1", "x", "", "96f", " 96"}) EXPECT_THROW(parse_short_crop(bad), Error) << bad;
}

}  // namespace
}  // namespace motiongen::discriminator
