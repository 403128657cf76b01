// Random-walk test sequences (smooth enough to look like joint angles).
#pragma once

#include <random>
#include <vector>

namespace motiongen::test {

inline std::vector<float> random_walk(std::mt19937& rng, int n) {
  std::normal_distribution<float> step(0, 1);
  std::vector<float> v(static_cast<std::size_t>(n));
  float x = 0;
  for (float& e : v) e = (x += step(rng));
  return v;
}

}  // namespace motiongen::test
