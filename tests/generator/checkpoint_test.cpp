#include <gtest/gtest.h>

#include <string>

#include "generator/tiny_walk_fixture.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "support/test_data.h"

namespace motiongen::generator {
namespace {

// With and without the weight average (whose state the checkpoint carries).
TEST_F(TinyWalk, ResumeFromACheckpointGivesTheUninterruptedResult) {
  MOTIONGEN_REQUIRE_DATA();
  for (double ema : {0.0, 0.9}) {
    Settings s = tiny();
    s.epochs = 4;
    s.dropout = 0.3;  // dropout draws from torch's generator: its state must be resumed too
    s.layers = 2;
    s.ema = ema;
    const Model full = train(*clips_, "walk", s);
    Settings first = s;
    first.epochs = 2;
    first.checkpoint = ::testing::TempDir() + "/walk-ema" + std::to_string(ema) + ".ckpt";
    train(*clips_, "walk", first);  // "killed" after epoch 2
    TrainReport rep;
    const Model resumed = train(*clips_, "walk", s, &rep, {}, first.checkpoint);
    EXPECT_EQ(rep.epochs.size(), 4u);
    const Clip& seed = (*clips_)[2].clip;
    EXPECT_EQ(resumed.generate(seed, 100).data(), full.generate(seed, 100).data()) << "ema " << ema;
    // A checkpoint of other settings is refused.
    Settings other = s;
    other.window = 40;
    EXPECT_THROW(train(*clips_, "walk", other, nullptr, {}, first.checkpoint), Error);
    if (ema > 0) {  // one made without the average cannot resume with it
      Settings plain = first;
      plain.ema = 0;
      plain.checkpoint = ::testing::TempDir() + "/walk-plain.ckpt";
      train(*clips_, "walk", plain);
      EXPECT_THROW(train(*clips_, "walk", s, nullptr, {}, plain.checkpoint), Error);
      Settings without = s;  // nor one made with it without it
      without.ema = 0;
      EXPECT_THROW(train(*clips_, "walk", without, nullptr, {}, first.checkpoint), Error);
    }
  }
}

// A checkpoint cut short (a copy, a full disk) is refused, never resumed from.
TEST_F(TinyWalk, ACheckpointCutShortIsRefused) {
  MOTIONGEN_REQUIRE_DATA();
  Settings s = tiny();
  s.checkpoint = ::testing::TempDir() + "/walk-cut.ckpt";
  train(*clips_, "walk", s);
  const std::string bytes = read_file(s.checkpoint);
  const std::string cut = ::testing::TempDir() + "/walk-cut-short.ckpt";
  for (const std::size_t size :
       {std::size_t{0}, std::size_t{10}, std::size_t{40}, bytes.size() / 2, bytes.size() - 1}) {
    write_file_atomic(cut, bytes.substr(0, size));
    Settings more = s;
    more.epochs = 3;
    more.checkpoint.clear();
    EXPECT_THROW(train(*clips_, "walk", more, nullptr, {}, cut), Error) << size << " bytes";
  }
}

}  // namespace
}  // namespace motiongen::generator
