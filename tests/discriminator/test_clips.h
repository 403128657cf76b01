// Clips the discriminator tests train and recognise: HDM05's actors (shared
// data) and synthetic sines on a real CMU skeleton.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "motiongen/discriminator/discriminator.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/io.h"
#include "support/test_data.h"

namespace motiongen::discriminator {

// HDM05's squat, hop, rotate and grab clips, loaded once (none without the
// shared data: every test of the suite begins with MOTIONGEN_REQUIRE_DATA).
class RealData : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!test::have_data()) return;
    const Manifest& m = test::manifest();
    DatasetFilter f;
    f.dataset = "HDM05";
    f.styles = {"squat", "hop", "rotate", "grab"};
    clips_ = new std::vector<DatasetClip>(load_dataset(m, m.root, f));
  }
  static void TearDownTestSuite() {
    delete clips_;
    clips_ = nullptr;
  }
  // Every clip of one actor, as training clips.
  static std::vector<TrainingClip> actor(const std::string& subject) {
    std::vector<TrainingClip> out;
    for (const DatasetClip& c : *clips_)
      if (c.row->subject == subject) out.push_back({c.row->path, c.row->subject, c.row->style, c.clip});
    return out;
  }
  inline static std::vector<DatasetClip>* clips_ = nullptr;
};

inline std::shared_ptr<const Skeleton> cmu_skeleton() { return parse_asf(read_file(test::data_path("cmu/35/35.asf"))); }

// Synthetic clips on a real CMU skeleton: every rotational DOF follows a
// sine whose period and amplitude set the "style".
inline Clip synthetic(const std::shared_ptr<const Skeleton>& sk, double period, double amplitude, std::mt19937& rng) {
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
inline std::vector<TrainingClip> slow_and_fast(const std::shared_ptr<const Skeleton>& sk, int n, std::mt19937& rng) {
  std::vector<TrainingClip> training;
  for (int k = 0; k < n; ++k) {
    training.push_back({"a" + std::to_string(k), "s", "slow", synthetic(sk, 120, 30, rng)});
    training.push_back({"b" + std::to_string(k), "s", "fast", synthetic(sk, 40, 30, rng)});
  }
  return training;
}

// A short cyclic clip (shorter than the window, like CMU's runs): period 80
// frames, starting at a random phase; the style is the waveform's shape.
inline Clip short_cycle(const std::shared_ptr<const Skeleton>& sk, bool harmonic, int frames, std::mt19937& rng) {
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

}  // namespace motiongen::discriminator
