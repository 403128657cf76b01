// A ridge classifier (one-vs-rest least squares on +-1 targets with an L2
// penalty), as MiniRocket's paper pairs with its transform. Features are
// centred and scaled to unit norm over the training samples; the fit is
// solved in the dual (an n x n Gram matrix, n samples << features) through
// its eigendecomposition, so every candidate penalty costs one product.
// The penalty is chosen by cross-validation over groups (the windows of one
// clip stay on one side), scored by group accuracy (mean decision over the
// group's samples), ties broken by the smaller squared error, then the
// larger penalty.
#pragma once

#include <vector>

namespace motiongen::recognition {

struct RidgeSettings {
  // Candidate penalties: 10^-3 ... 10^3, ten values evenly spaced in log (the paper's).
  std::vector<double> alphas = default_alphas();
  int folds = 5;  // cross-validation folds over groups (fewer groups: one group per fold)
  static std::vector<double> default_alphas();
  void validate() const;  // throws Error
};

struct RidgeClassifier {
  int features = 0, classes = 0;
  double alpha = 0;
  std::vector<float> mean, inv_norm;  // per feature: centre and 1 / norm (training samples)
  std::vector<float> weights;         // features x classes, row-major
  std::vector<float> intercept;       // per class
  // Decision values of one sample (features floats) into out (classes).
  void decision(const float* x, double* out) const;
};

// What the penalty search measured, per candidate penalty.
struct RidgeSearch {
  std::vector<double> alphas, group_accuracy, squared_error;
  double chosen = 0;
};

// Samples are rows of x (n x p, row-major); labels in [0, classes).
RidgeClassifier fit_ridge(const std::vector<float>& x, int n, int p, const std::vector<int>& labels, int classes,
                          double alpha);
// The penalty chosen by cross-validation over `groups` (one id per sample),
// then the fit on every sample with it.
RidgeClassifier fit_ridge_cv(const std::vector<float>& x, int n, int p, const std::vector<int>& labels, int classes,
                             const std::vector<int>& groups, const RidgeSettings& settings,
                             RidgeSearch* search = nullptr);

}  // namespace motiongen::recognition
