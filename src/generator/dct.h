// The orthonormal DCT-II basis the DCT-domain predictor (Arch::dct) works in:
// row k of the n x n matrix is the k-th cosine over n frames, so that
// coefficients = D x and, D being orthogonal, x = D^T coefficients. No torch.
#pragma once

#include <vector>

namespace motiongen::generator {

// n x n, row-major: D[k][t] = sqrt((k == 0 ? 1 : 2) / n) cos(pi (2t + 1) k / (2n)).
std::vector<double> dct_matrix(int n);

}  // namespace motiongen::generator
