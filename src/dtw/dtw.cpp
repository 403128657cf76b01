#include "motiongen/dtw/dtw.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "motiongen/mocap/error.h"

namespace motiongen::dtw {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
}

void band_windows(int n, int m, const Band& band, std::vector<int>& lo, std::vector<int>& hi) {
  if (n <= 0 || m <= 0) throw Error("DTW of an empty sequence");
  if (band.radius < 0) throw Error("DTW band radius must be >= 0");
  lo.resize(static_cast<std::size_t>(n));
  hi.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    int l = 0, h = m - 1;
    if (!band.full) {
      const double c = n == 1 ? 0.0 : static_cast<double>(i) * (m - 1) / (n - 1);
      l = std::max(0, static_cast<int>(std::ceil(c - band.radius - 1e-9)));
      h = std::min(m - 1, static_cast<int>(std::floor(c + band.radius + 1e-9)));
      if (h < l) l = h = std::min(m - 1, static_cast<int>(std::lround(c)));  // radius 0 between columns
    }
    if (i == 0) l = 0;
    if (i == n - 1) h = m - 1;
    if (i > 0) l = std::min(l, hi[static_cast<std::size_t>(i - 1)] + 1);
    h = std::max(h, l);
    lo[static_cast<std::size_t>(i)] = l;
    hi[static_cast<std::size_t>(i)] = h;
  }
}

float distance(const float* a, int n, int as, const float* b, int m, int bs, const Band& band, Workspace& ws) {
  band_windows(n, m, band, ws.lo, ws.hi);
  // Cells outside the previous row's window are never read, so no reset.
  if (ws.prev.size() < static_cast<std::size_t>(m)) {
    ws.prev.resize(static_cast<std::size_t>(m));
    ws.cur.resize(static_cast<std::size_t>(m));
  }
  float* prev = ws.prev.data();
  float* cur = ws.cur.data();
  int plo = 0, phi = -1;  // previous row's window (empty before row 0)
  for (int i = 0; i < n; ++i) {
    const int lo = ws.lo[static_cast<std::size_t>(i)], hi = ws.hi[static_cast<std::size_t>(i)];
    const float ai = a[static_cast<std::ptrdiff_t>(i) * as];
    float left = kInf;
    for (int j = lo; j <= hi; ++j) {
      const float up = (j >= plo && j <= phi) ? prev[j] : kInf;
      const float diag = (j - 1 >= plo && j - 1 <= phi) ? prev[j - 1] : kInf;
      float best = std::min(left, std::min(up, diag));
      if (i == 0 && j == 0) best = 0;
      left = best + std::abs(ai - b[static_cast<std::ptrdiff_t>(j) * bs]);
      cur[j] = left;
    }
    std::swap(prev, cur);
    plo = lo;
    phi = hi;
  }
  return prev[m - 1];
}

float distance_with_path(const float* a, int n, int as, const float* b, int m, int bs, const Band& band, Workspace& ws,
                         std::vector<std::pair<int, int>>& path) {
  band_windows(n, m, band, ws.lo, ws.hi);
  ws.row_offset.resize(static_cast<std::size_t>(n) + 1);
  ws.row_offset[0] = 0;
  for (int i = 0; i < n; ++i)
    ws.row_offset[static_cast<std::size_t>(i) + 1] = ws.row_offset[static_cast<std::size_t>(i)] +
                                                     ws.hi[static_cast<std::size_t>(i)] -
                                                     ws.lo[static_cast<std::size_t>(i)] + 1;
  ws.matrix.resize(static_cast<std::size_t>(ws.row_offset[static_cast<std::size_t>(n)]));
  auto at = [&](int i, int j) -> float {
    if (i < 0 || j < ws.lo[static_cast<std::size_t>(i)] || j > ws.hi[static_cast<std::size_t>(i)]) return kInf;
    return ws.matrix[static_cast<std::size_t>(ws.row_offset[static_cast<std::size_t>(i)] + j -
                                              ws.lo[static_cast<std::size_t>(i)])];
  };
  for (int i = 0; i < n; ++i) {
    const int lo = ws.lo[static_cast<std::size_t>(i)], hi = ws.hi[static_cast<std::size_t>(i)];
    const float ai = a[static_cast<std::ptrdiff_t>(i) * as];
    float* row = ws.matrix.data() + ws.row_offset[static_cast<std::size_t>(i)] - lo;
    for (int j = lo; j <= hi; ++j) {
      float best =
          (i == 0 && j == 0) ? 0.0f : std::min(j > lo ? row[j - 1] : kInf, std::min(at(i - 1, j), at(i - 1, j - 1)));
      row[j] = best + std::abs(ai - b[static_cast<std::ptrdiff_t>(j) * bs]);
    }
  }
  path.clear();
  int i = n - 1, j = m - 1;
  path.emplace_back(i, j);
  while (i > 0 || j > 0) {
    const float d = at(i - 1, j - 1), u = at(i - 1, j), l = j > 0 ? at(i, j - 1) : kInf;
    if (d <= u && d <= l) {
      --i;
      --j;
    } else if (u <= l) {
      --i;
    } else {
      --j;
    }
    path.emplace_back(i, j);
  }
  std::reverse(path.begin(), path.end());
  return at(n - 1, m - 1);
}

}  // namespace motiongen::dtw
