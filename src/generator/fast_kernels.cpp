#include "generator/fast_kernels.h"

#include <algorithm>

namespace motiongen::generator {

// out[0, m) = b + sum over j of x[j] * wt[j m, j m + m), summed in order of j
// for every output (so the result does not depend on how the compiler
// vectorises the loop over outputs: contiguous rows of wt, no reduction).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
void affine_t(const float* __restrict wt, const float* __restrict b, const float* __restrict x, int n, int m,
              float* __restrict out) {
  std::copy(b, b + m, out);
  const std::ptrdiff_t mm = m;
  int j = 0;
  for (; j + 4 <= n; j += 4) {
    const float x0 = x[j], x1 = x[j + 1], x2 = x[j + 2], x3 = x[j + 3];
    const float* __restrict w0 = wt + j * mm;
    const float* __restrict w1 = w0 + mm;
    const float* __restrict w2 = w1 + mm;
    const float* __restrict w3 = w2 + mm;
    for (int i = 0; i < m; ++i) out[i] = (((out[i] + w0[i] * x0) + w1[i] * x1) + w2[i] * x2) + w3[i] * x3;
  }
  for (; j < n; ++j) {
    const float xj = x[j];
    const float* __restrict w = wt + j * mm;
    for (int i = 0; i < m; ++i) out[i] += w[i] * xj;
  }
}

// [rows, cols] row-major -> [cols, rows] row-major.
std::vector<float> transposed(const float* a, int rows, int cols) {
  std::vector<float> t(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      t[static_cast<std::size_t>(c) * static_cast<std::size_t>(rows) + static_cast<std::size_t>(r)] =
          a[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c)];
  return t;
}

}  // namespace motiongen::generator
