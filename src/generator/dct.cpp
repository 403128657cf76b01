#include "generator/dct.h"

#include <cmath>

#include "motiongen/mocap/error.h"

namespace motiongen::generator {

std::vector<double> dct_matrix(int n) {
  if (n < 1) throw Error("a DCT needs at least one frame");
  const double pi = std::acos(-1.0);
  std::vector<double> d(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double scale = std::sqrt((k == 0 ? 1.0 : 2.0) / n);
    for (int t = 0; t < n; ++t)
      d[static_cast<std::size_t>(k) * static_cast<std::size_t>(n) + static_cast<std::size_t>(t)] =
          scale * std::cos(pi * (2.0 * t + 1.0) * k / (2.0 * n));
  }
  return d;
}

}  // namespace motiongen::generator
