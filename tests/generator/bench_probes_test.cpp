#include "generator/bench_probes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace motiongen::generator {
namespace {

// The bench's probes run on a small network; the fast copy has its shape and
// steps to finite values.
TEST(GeneratorBenchProbes, RunOnASmallNetwork) {
  Settings s = Settings::paper();
  s.hidden = 8;
  s.threads = 1;
  TrainingStepProbe training(s, 5, 4, 12);
  EXPECT_NO_THROW(training.step());
  LibtorchStepProbe libtorch(s, 5);
  EXPECT_NO_THROW(libtorch.step());
  const FastNet fast = random_fast_net(s, 5);
  EXPECT_EQ(fast.features(), 5);
  EXPECT_EQ(fast.hidden(), 8);
  EXPECT_EQ(fast.layers(), s.layers);
  FastNet::State st = fast.make_state();
  std::vector<float> x(5, 0.5f), y(5);
  fast.step(x.data(), st, y.data());
  for (float v : y) EXPECT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace motiongen::generator
