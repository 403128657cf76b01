// The float kernels of the hand-written batch-1 inference paths (FastNet,
// FastDct). No torch.
#pragma once

#include <vector>

namespace motiongen::generator {

// out[0, m) = b + sum over j < n of x[j] * wt[j m, j m + m): a dense layer
// with its weight given transposed (n inputs x m outputs, row-major), summed
// in order of j for every output.
void affine_t(const float* __restrict wt, const float* __restrict b, const float* __restrict x, int n, int m,
              float* __restrict out);

// [rows, cols] row-major -> [cols, rows] row-major.
std::vector<float> transposed(const float* a, int rows, int cols);

}  // namespace motiongen::generator
