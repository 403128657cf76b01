// Data-parallel training: ranks are separate processes (the motiongen
// executable, as a user runs them), their model files compared here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "motiongen/generator/generator.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "support/test_data.h"

namespace motiongen::generator {
namespace {

#ifdef MOTIONGEN_CLI

std::string dir() { return ::testing::TempDir() + "/distributed"; }

// `motiongen ARGS` (stdout and stderr to LOG); its exit status.
int motiongen(const std::string& args, const std::string& log) {
  const std::string cmd = std::string(MOTIONGEN_CLI) + " " + args + " >" + log + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

// A small model trained on three walks: dropout 0 (its masks would differ per rank).
std::string train_args(const std::string& out, int batch) {
  return "generator train --manifest " + test::data_path("MANIFEST.tsv") +
         " --style walk --trials 35_01,35_02,35_03 --hidden 24 --layers 1 --rollout 3 --window 20 --epochs 3"
         " --threads 1 --seed 11 --dropout 0 --batch " +
         std::to_string(batch) + " -o " + out;
}

// The largest difference between two models' parameters.
double max_difference(const Model& a, const Model& b) {
  const auto pa = a.parameters(), pb = b.parameters();
  EXPECT_EQ(pa.size(), pb.size());
  double worst = 0;
  for (std::size_t i = 0; i < pa.size() && i < pb.size(); ++i) {
    EXPECT_EQ(pa[i].first, pb[i].first);
    EXPECT_EQ(pa[i].second.size(), pb[i].second.size());
    for (std::size_t k = 0; k < pa[i].second.size() && k < pb[i].second.size(); ++k)
      worst = std::max(worst, static_cast<double>(std::abs(pa[i].second[k] - pb[i].second[k])));
  }
  return worst;
}

TEST(Distributed, TwoRanksTrainTheModelOneRankTrainsWithTheDoubledBatch) {
  MOTIONGEN_REQUIRE_DATA();
  std::system(("rm -rf " + dir() + " && mkdir -p " + dir()).c_str());
  const std::string d = dir();
  ASSERT_EQ(motiongen("launch --nproc 2 -- " + train_args(d + "/two.gen", 4), d + "/two.log"), 0)
      << read_file(d + "/two.log");
  ASSERT_EQ(motiongen(train_args(d + "/one.gen", 8), d + "/one.log"), 0) << read_file(d + "/one.log");
  ASSERT_EQ(motiongen(train_args(d + "/half.gen", 4), d + "/half.log"), 0) << read_file(d + "/half.log");
  const Model two = Model::load(d + "/two.gen"), one = Model::load(d + "/one.gen"), half = Model::load(d + "/half.gen");
  EXPECT_LT(max_difference(two, one), 1e-5);
  // What the test tells apart: one rank at the per-rank batch trains another model.
  EXPECT_GT(max_difference(two, half), 1e-3);
  const std::string log = read_file(d + "/two.log");
  EXPECT_NE(log.find("global batch 8 (2 ranks x 4)"), std::string::npos) << log;
  EXPECT_NE(log.find("rank 1 of 2: "), std::string::npos) << log;
  // Only rank 0 writes: the one model file and its checkpoint.
  EXPECT_TRUE(std::filesystem::exists(d + "/two.gen.ckpt"));
}

// Three ranks (an odd world size, a last global batch that leaves a rank
// without windows) against one rank at the tripled batch.
TEST(Distributed, ThreeRanksTrainTheModelOneRankTrainsWithTheTripledBatch) {
  MOTIONGEN_REQUIRE_DATA();
  std::system(("rm -rf " + dir() + "-3 && mkdir -p " + dir() + "-3").c_str());
  const std::string d = dir() + "-3";
  ASSERT_EQ(motiongen("launch --nproc 3 -- " + train_args(d + "/three.gen", 4), d + "/three.log"), 0)
      << read_file(d + "/three.log");
  ASSERT_EQ(motiongen(train_args(d + "/one.gen", 12), d + "/one.log"), 0) << read_file(d + "/one.log");
  EXPECT_LT(max_difference(Model::load(d + "/three.gen"), Model::load(d + "/one.gen")), 1e-5);
  EXPECT_NE(read_file(d + "/three.log").find("global batch 12 (3 ranks x 4)"), std::string::npos);
}

// One command per rank, meeting at rank 0's TCP store (as on two hosts): the
// model of the same run through `launch` (a file store).
TEST(Distributed, RanksMeetingOverTcpTrainTheSameModelAsLaunch) {
  MOTIONGEN_REQUIRE_DATA();
  std::system(("rm -rf " + dir() + "-tcp && mkdir -p " + dir() + "-tcp").c_str());
  const std::string d = dir() + "-tcp";
  const std::string port = std::to_string(20000 + ::getpid() % 30000);
  const std::string rank =
      train_args(d + "/tcp.gen", 4) + " --world-size 2 --rendezvous tcp://127.0.0.1:" + port + " --timeout 30 --rank ";
  const std::string both = "(" + std::string(MOTIONGEN_CLI) + " " + rank + "1 >" + d + "/r1.log 2>&1 &); " +
                           std::string(MOTIONGEN_CLI) + " " + rank + "0 >" + d + "/r0.log 2>&1";
  const int rc = std::system(both.c_str());
  ASSERT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : 128, 0) << read_file(d + "/r0.log");
  ASSERT_EQ(motiongen("launch --nproc 2 -- " + train_args(d + "/launch.gen", 4), d + "/launch.log"), 0)
      << read_file(d + "/launch.log");
  EXPECT_EQ(read_file(d + "/tcp.gen"), read_file(d + "/launch.gen"));
}

// Ranks given other data (or settings) stop before their steps mismatch, each saying why.
TEST(Distributed, RanksWithOtherDataFailBeforeTheirFirstStep) {
  MOTIONGEN_REQUIRE_DATA();
  std::system(("rm -rf " + dir() + "-other && mkdir -p " + dir() + "-other").c_str());
  const std::string d = dir() + "-other";
  const std::string spread = " --world-size 2 --timeout 60 --rendezvous file://" + d + "/store --rank ";
  std::string rank1 = train_args(d + "/m.gen", 4) + spread + "1";
  rank1.replace(rank1.find("35_01,35_02,35_03"), 17, "35_01,35_02,35_04");
  const std::string both = "(" + std::string(MOTIONGEN_CLI) + " " + rank1 + " >" + d + "/r1.log 2>&1 &); " +
                           std::string(MOTIONGEN_CLI) + " " + train_args(d + "/m.gen", 4) + spread + "0 >" + d +
                           "/r0.log 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(both.c_str());
  EXPECT_NE(WIFEXITED(rc) ? WEXITSTATUS(rc) : 128, 0);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30);
  const std::string log = read_file(d + "/r0.log");
  EXPECT_NE(log.find("rank 0 of 2: the ranks do not train on the same data and settings as rank 0"), std::string::npos)
      << log;
  EXPECT_FALSE(std::filesystem::exists(d + "/m.gen"));
}

TEST(Distributed, ARankAloneAtTheRendezvousFailsWithinTheTimeoutNamingIt) {
  MOTIONGEN_REQUIRE_DATA();
  std::system(("rm -rf " + dir() + "-alone && mkdir -p " + dir() + "-alone").c_str());
  const std::string d = dir() + "-alone";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = motiongen(
      train_args(d + "/m.gen", 4) + " --world-size 2 --rank 0 --timeout 2 --rendezvous file://" + d + "/store",
      d + "/log");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(rc, 0);
  EXPECT_LT(seconds, 30);
  const std::string log = read_file(d + "/log");
  EXPECT_NE(log.find("rank 0 of 2: rendezvous failed within 2 s, 1 of 2 ranks joined"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(d + "/m.gen"));
}

#endif

TEST(Distributed, SettingsAreValidated) {
  Settings s;
  s.distributed.world_size = 2;
  s.distributed.rank = 2;
  s.distributed.rendezvous = "file:///tmp/x";
  EXPECT_THROW(s.validate(), Error);
  s.distributed.rank = 1;
  EXPECT_NO_THROW(s.validate());
  s.distributed.rendezvous = "udp://host:1";
  EXPECT_THROW(s.validate(), Error);
  s.distributed.rendezvous = "tcp://127.0.0.1:29500";
  s.distributed.timeout_seconds = 0;
  EXPECT_THROW(s.validate(), Error);
  s.distributed = Distributed{};
  EXPECT_NO_THROW(s.validate());  // one process: no rendezvous needed
}

}  // namespace
}  // namespace motiongen::generator
