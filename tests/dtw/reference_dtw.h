// Plain textbook O(n*m) DTW (full matrix, double precision): the reference
// the fast kernels are tested and benchmarked against. The band rule is
// written out again here from its definition in src/dtw/dtw.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace motiongen::test {

inline bool reference_in_band(int i, int j, int n, int m, int radius, bool full) {
  if (full) return true;
  const double c = n == 1 ? 0.0 : static_cast<double>(i) * (m - 1) / (n - 1);
  return j >= std::ceil(c - radius - 1e-9) && j <= std::floor(c + radius + 1e-9);
}

inline double reference_dtw(const std::vector<float>& a, const std::vector<float>& b, int radius = 3,
                            bool full = true) {
  const int n = static_cast<int>(a.size()), m = static_cast<int>(b.size());
  const double inf = std::numeric_limits<double>::infinity();
  // Allowed cells: the band, plus row 0 from column 0, the last row to column
  // m-1, and each row starting no later than one past the previous row's end.
  std::vector<std::vector<char>> ok(static_cast<std::size_t>(n), std::vector<char>(static_cast<std::size_t>(m), 0));
  int prev_hi = -1;
  for (int i = 0; i < n; ++i) {
    int lo = m, hi = -1;
    for (int j = 0; j < m; ++j)
      if (reference_in_band(i, j, n, m, radius, full)) {
        lo = std::min(lo, j);
        hi = std::max(hi, j);
      }
    if (hi < lo) {  // no column within the radius: the nearest one
      const double c = n == 1 ? 0.0 : static_cast<double>(i) * (m - 1) / (n - 1);
      lo = hi = std::min(m - 1, static_cast<int>(std::lround(c)));
    }
    if (i == 0) lo = 0;
    if (i == n - 1) hi = m - 1;
    if (i > 0) lo = std::min(lo, prev_hi + 1);
    hi = std::max(hi, lo);
    for (int j = lo; j <= hi; ++j) ok[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = 1;
    prev_hi = hi;
  }
  std::vector<std::vector<double>> d(static_cast<std::size_t>(n),
                                     std::vector<double>(static_cast<std::size_t>(m), inf));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      if (!ok[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]) continue;
      const double cost =
          std::abs(static_cast<double>(a[static_cast<std::size_t>(i)]) - b[static_cast<std::size_t>(j)]);
      double best = (i == 0 && j == 0) ? 0.0 : inf;
      if (i > 0) best = std::min(best, d[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(j)]);
      if (j > 0) best = std::min(best, d[static_cast<std::size_t>(i)][static_cast<std::size_t>(j - 1)]);
      if (i > 0 && j > 0) best = std::min(best, d[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(j - 1)]);
      d[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = best + cost;
    }
  return d[static_cast<std::size_t>(n - 1)][static_cast<std::size_t>(m - 1)];
}

// Classic DTW with no band at all, written the shortest way.
inline double classic_dtw(const std::vector<float>& a, const std::vector<float>& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<double> d((n + 1) * (m + 1), std::numeric_limits<double>::infinity());
  d[0] = 0;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j)
      d[i * (m + 1) + j] = std::abs(static_cast<double>(a[i - 1]) - b[j - 1]) +
                           std::min({d[(i - 1) * (m + 1) + j], d[i * (m + 1) + j - 1], d[(i - 1) * (m + 1) + j - 1]});
  return d[n * (m + 1) + m];
}

}  // namespace motiongen::test
