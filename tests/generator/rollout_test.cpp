#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "generator/tiny_walk_fixture.h"
#include "motiongen/features/features.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "support/test_data.h"

namespace motiongen::generator {
namespace {

TEST_F(TinyWalk, TenThousandFramesStayFiniteInRangeAndLoadAsAmcAndBvh) {
  MOTIONGEN_REQUIRE_DATA();
  TrainReport rep;
  const Model m = train(*clips_, "walk", tiny(), &rep);
  EXPECT_EQ(rep.epochs.size(), 2u);
  EXPECT_EQ(rep.val_clips.size(), 1u);
  EXPECT_GT(rep.train_windows, 0);
  const Clip& seed = (*clips_)[0].clip;
  const Clip gen = m.generate(seed, 10000);
  ASSERT_EQ(gen.frames(), 10000);
  // Every rotational channel stays within the training range (up to the
  // whole-turn median shift of the features).
  std::vector<float> lo, hi;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < clips_->size(); ++i) {
    if (std::find(rep.val_clips.begin(), rep.val_clips.end(), (*clips_)[i].id) != rep.val_clips.end()) continue;
    const Clip f = generator_features((*clips_)[i].clip, m.settings().root);
    if (names.empty()) {
      names = f.channel_names();
      lo.assign(names.size(), 1e30f);
      hi.assign(names.size(), -1e30f);
    }
    for (int t = 0; t < f.frames(); ++t)
      for (int c = 0; c < f.channels(); ++c) {
        lo[static_cast<std::size_t>(c)] = std::min(lo[static_cast<std::size_t>(c)], f.at(t, c));
        hi[static_cast<std::size_t>(c)] = std::max(hi[static_cast<std::size_t>(c)], f.at(t, c));
      }
  }
  int checked = 0;
  for (int c = 0; c < gen.channels(); ++c) {
    const std::string& name = gen.channel_names()[static_cast<std::size_t>(c)];
    const auto it = std::find(names.begin(), names.end(), name == "root.ty" ? std::string("root.height") : name);
    for (int f = 0; f < gen.frames(); ++f) {
      ASSERT_TRUE(std::isfinite(gen.at(f, c))) << name << " frame " << f;
      if (it == names.end()) continue;
      const std::size_t k = static_cast<std::size_t>(it - names.begin());
      ASSERT_GE(gen.at(f, c), lo[k] - 1e-3f) << name << " frame " << f;
      ASSERT_LE(gen.at(f, c), hi[k] + 1e-3f) << name << " frame " << f;
    }
    checked += it == names.end() ? 0 : 1;
  }
  EXPECT_EQ(checked, 57);  // 56 rotational DOF below the root + root height (root.ty)
  // The root's pitch and roll (its heading is free) stay in range too.
  ASSERT_EQ(m.settings().root, RootFrame::heading);
  const features::RootHeading split(*seed.skeleton());
  const std::size_t pitch =
      static_cast<std::size_t>(std::find(names.begin(), names.end(), "root.pitch") - names.begin());
  const std::size_t roll = static_cast<std::size_t>(std::find(names.begin(), names.end(), "root.roll") - names.begin());
  ASSERT_LT(roll, names.size());
  for (int f = 0; f < gen.frames(); f += 7) {
    const auto h = split.split(gen.row(f), gen.angle_unit());
    ASSERT_GE(h[1], lo[pitch] - 1e-2f) << f;
    ASSERT_LE(h[1], hi[pitch] + 1e-2f) << f;
    ASSERT_GE(h[2], lo[roll] - 1e-2f) << f;
    ASSERT_LE(h[2], hi[roll] + 1e-2f) << f;
  }
  // The root moves forward: a walk covers ground.
  const int tz = gen.find_channel("root.tz"), tx = gen.find_channel("root.tx");
  const double travelled = std::hypot(gen.at(9999, tx) - gen.at(0, tx), gen.at(9999, tz) - gen.at(0, tz));
  EXPECT_GT(travelled, 1.0);
  // Written and read back by the foundation's readers.
  const Clip amc = parse_amc(write_amc(gen), *sk_);
  EXPECT_EQ(amc.frames(), 10000);
  const Clip bvh = parse_bvh(write_bvh(acclaim_to_bvh(gen)));
  EXPECT_EQ(bvh.frames(), 10000);
}

// generate() of a trained model on the fast path against the libtorch path:
// the same frames within 1e-3 (degrees for rotations, the skeleton's length
// units for the root, which integrates the velocities over the frames).
TEST_F(TinyWalk, FastGenerateEqualsLibtorchGenerate) {
  MOTIONGEN_REQUIRE_DATA();
  Settings s = tiny();
  s.layers = 2;
  s.hidden = 24;
  s.epochs = 1;
  Model m = train(*clips_, "walk", s);
  const Clip& seed = (*clips_)[1].clip;
  const Clip fast = m.generate(seed, 400);
  m.set_inference(Inference::libtorch);
  const Clip ref = m.generate(seed, 400);
  ASSERT_EQ(fast.frames(), ref.frames());
  ASSERT_EQ(fast.channels(), ref.channels());
  double worst = 0;
  for (int f = 0; f < ref.frames(); ++f)
    for (int c = 0; c < ref.channels(); ++c) {
      ASSERT_NEAR(fast.at(f, c), ref.at(f, c), 1e-3)
          << ref.channel_names()[static_cast<std::size_t>(c)] << " frame " << f;
      worst = std::max(worst, std::abs(static_cast<double>(fast.at(f, c)) - ref.at(f, c)));
    }
  char diff[32];
  std::snprintf(diff, sizeof diff, "%.3g", worst);
  RecordProperty("max_abs_diff", diff);
  // The sequence and repair paths, which call generate(), agree as well.
  const Clip rep_ref = repair(m, seed, {"lfemur"}, 100, 159);
  m.set_inference(Inference::fast);
  const Clip rep_fast = repair(m, seed, {"lfemur"}, 100, 159);
  for (int f = 100; f <= 159; ++f)
    for (int c = 0; c < seed.channels(); ++c) ASSERT_NEAR(rep_fast.at(f, c), rep_ref.at(f, c), 1e-3) << "frame " << f;
}

TEST_F(TinyWalk, HeadingFrameGenerationDoesNotDependOnWhichWayThePerformerFaces) {
  MOTIONGEN_REQUIRE_DATA();
  const Clip& seed = (*clips_)[0].clip;
  const Clip seed_turned = turned(seed, 100);
  Settings s = tiny();
  s.root = RootFrame::heading;
  TrainReport rep;
  const Model m = train(*clips_, "walk", s, &rep);
  EXPECT_EQ(m.settings().root, RootFrame::heading);
  // Generation from the turned seed is the generation from the seed, turned.
  const Clip ga = m.generate(seed, 300), gb = m.generate(seed_turned, 300);
  const Clip ga_turned = turned(ga, 100);
  const features::RootHeading split(*seed.skeleton());
  for (int f = 0; f < ga.frames(); f += 13) {
    const auto ha = split.split(ga_turned.row(f), ga.angle_unit()), hb = split.split(gb.row(f), gb.angle_unit());
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(std::remainder(ha[static_cast<std::size_t>(k)] - hb[static_cast<std::size_t>(k)], 360.0), 0, 1e-2)
          << f;
    for (int c = 0; c < ga.channels(); ++c) {
      const std::string& n = ga.channel_names()[static_cast<std::size_t>(c)];
      if (n == "root.rx" || n == "root.ry" || n == "root.rz") continue;
      ASSERT_NEAR(ga_turned.at(f, c), gb.at(f, c), 2e-2) << n << " frame " << f;
    }
  }
  // The root's angles continue the seed's without a jump.
  for (const char* n : {"root.rx", "root.ry", "root.rz"}) {
    const int c = seed.find_channel(n);
    EXPECT_LT(std::abs(ga.at(0, c) - seed.at(seed.frames() - 1, c)), 5.0) << n;
  }
  // Saved and loaded with its root frame; errors on the AMC root angles are
  // normalised by the world-frame ranges of the same training clips.
  const std::string path = ::testing::TempDir() + "/walk-heading.gen";
  m.save(path);
  const Model l = Model::load(path);
  EXPECT_EQ(l.settings().root, RootFrame::heading);
  EXPECT_EQ(l.generate(seed, 50).data(), m.generate(seed, 50).data());
  float lo = 0, hi = 0;
  ASSERT_TRUE(l.training_range("root.rx", &lo, &hi));
  EXPECT_LT(lo, hi);
  ASSERT_TRUE(l.training_range("root.pitch", &lo, &hi));
  EXPECT_LT(hi - lo, 40.0f);
  Settings world = tiny();
  world.root = RootFrame::world;
  EXPECT_FALSE(train(*clips_, "walk", world).training_range("root.pitch", &lo, &hi));
}

}  // namespace
}  // namespace motiongen::generator
