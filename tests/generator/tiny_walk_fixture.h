// Four walks of subject 35 (the shared data) and a tiny model's settings:
// the data the generator's training and generation tests share.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "motiongen/features/features.h"
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/convert.h"
#include "support/test_data.h"

namespace motiongen::generator {

class TinyWalk : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!test::have_data()) return;  // every test skips (MOTIONGEN_REQUIRE_DATA)
    sk_ = new std::shared_ptr<const Skeleton>(load_asf(test::data_path("cmu/35/35.asf")));
    clips_ = new std::vector<TrainingClip>;
    for (const char* t : {"35_01", "35_02", "35_03", "35_04"})
      clips_->push_back({t, load_amc(test::data_path(std::string("cmu/35/") + t + ".amc"), *sk_)});
  }
  static void TearDownTestSuite() {
    delete clips_;
    delete sk_;
    clips_ = nullptr;
    sk_ = nullptr;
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
  inline static std::vector<TrainingClip>* clips_ = nullptr;
  inline static std::shared_ptr<const Skeleton>* sk_ = nullptr;
};

// The clip turned by `degrees` about the vertical: the root's heading and
// its horizontal position rotated, everything else as it was.
inline Clip turned(const Clip& clip, double degrees) {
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

}  // namespace motiongen::generator
