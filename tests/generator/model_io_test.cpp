#include <gtest/gtest.h>

#include <string>

#include "generator/tiny_walk_fixture.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "support/test_data.h"

namespace motiongen::generator {
namespace {

TEST_F(TinyWalk, SameSeedSameWeightsAndSaveLoadRoundTrip) {
  MOTIONGEN_REQUIRE_DATA();
  const Model a = train(*clips_, "walk", tiny());
  const Model b = train(*clips_, "walk", tiny());
  const Clip& seed = (*clips_)[1].clip;
  const Clip ga = a.generate(seed, 200), gb = b.generate(seed, 200);
  EXPECT_EQ(ga.data(), gb.data());
  const std::string path = ::testing::TempDir() + "/walk.gen";
  a.save(path);
  const Model c = Model::load(path);
  EXPECT_EQ(c.style(), "walk");
  EXPECT_EQ(c.generate(seed, 200).data(), ga.data());
  std::string bytes = read_file(path);
  bytes[bytes.size() / 2] ^= 1;
  write_file_atomic(path + ".bad", bytes);
  EXPECT_THROW(Model::load(path + ".bad"), Error);
  write_file_atomic(path + ".bad", bytes.substr(0, 40));
  EXPECT_THROW(Model::load(path + ".bad"), Error);
}

}  // namespace
}  // namespace motiongen::generator
