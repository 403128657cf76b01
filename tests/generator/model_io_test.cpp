#include <gtest/gtest.h>

#include <string>

#include "generator/tiny_walk_fixture.h"
#include "motiongen/mocap/container.h"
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

const std::string kSource = MOTIONGEN_SOURCE_DIR;

TEST(ModelFile, TinyModelFilesLoadAndSaveByteForByte) {
  for (const char* name : {"gen_paper_1x2.gen", "gen_residual_2x3.gen"}) {
    const std::string path = kSource + "/fuzz/corpus/generator_model/" + name;
    const std::string again = ::testing::TempDir() + "/again.gen";
    Model::load(path).save(again);
    EXPECT_EQ(read_file(again), read_file(path)) << name;
  }
}

// Fuzzing inputs: a float where an integer belongs, a billion hidden units, a
// weight that is not finite, a tensor given twice (another left uninitialised).
TEST(ModelFile, HostileFilesAreErrorsNamingTheFile) {
  for (const char* name : {"float_layers.gen", "huge_hidden.gen", "nan_weight.gen", "tensor_twice.gen"}) {
    const std::string path = kSource + "/tests/fixtures/fuzz/generator_model/" + name;
    try {
      Model::load(path);
      ADD_FAILURE() << name << " loaded";
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), path) << e.what();
    }
  }
}

TEST(ModelFile, DeeplyNestedFileIsAnErrorNotAStackOverflow) {
  const std::string path = ::testing::TempDir() + "/deep.gen";
  write_container(path, {"MOTIONGEN-GEN\n\0\0", 1, "generator model"}, std::string(1000000, '\x81') + '\0');
  EXPECT_THROW(Model::load(path), Error);
}

}  // namespace
}  // namespace motiongen::generator
