// The dual ridge fit against a direct (primal) solve; the penalty search.
#include "motiongen/recognition/ridge.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace motiongen::recognition {
namespace {

struct Data {
  int n = 0, p = 0, classes = 3;
  std::vector<float> x;
  std::vector<int> labels, groups;
};

Data make(int n, int p, unsigned seed, double noise) {
  Data d;
  d.n = n;
  d.p = p;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::vector<std::vector<double>> centre(3, std::vector<double>(static_cast<std::size_t>(p)));
  for (auto& c : centre)
    for (double& v : c) v = g(rng);
  for (int i = 0; i < n; ++i) {
    const int label = (i / 2) % 3;  // a group (two samples) has one label
    d.labels.push_back(label);
    d.groups.push_back(i / 2);  // pairs of samples share a group
    for (int j = 0; j < p; ++j)
      d.x.push_back(
          static_cast<float>(centre[static_cast<std::size_t>(label)][static_cast<std::size_t>(j)] + noise * g(rng)));
  }
  return d;
}

TEST(Ridge, DualFitEqualsTheDirectSolve) {
  const Data d = make(30, 12, 1, 1.0);
  const double alpha = 0.7;
  const RidgeClassifier r = fit_ridge(d.x, d.n, d.p, d.labels, d.classes, alpha);
  // Direct: standardise, then w = (Z^T Z + alpha I)^-1 Z^T (Y - mean Y).
  Eigen::MatrixXd z(d.n, d.p), y = Eigen::MatrixXd::Constant(d.n, 3, -1.0);
  for (int i = 0; i < d.n; ++i) {
    for (int j = 0; j < d.p; ++j) z(i, j) = d.x[static_cast<std::size_t>(i * d.p + j)];
    y(i, d.labels[static_cast<std::size_t>(i)]) = 1;
  }
  const Eigen::RowVectorXd mean = z.colwise().mean();
  z.rowwise() -= mean;
  const Eigen::RowVectorXd norm = z.colwise().norm();
  for (int j = 0; j < d.p; ++j) z.col(j) /= norm(j);
  const Eigen::RowVectorXd ymean = y.colwise().mean();
  const Eigen::MatrixXd w = (z.transpose() * z + alpha * Eigen::MatrixXd::Identity(d.p, d.p))
                                .ldlt()
                                .solve(z.transpose() * (y.rowwise() - ymean));
  for (int j = 0; j < d.p; ++j)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.weights[static_cast<std::size_t>(j * 3 + c)], w(j, c), 1e-4);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.intercept[static_cast<std::size_t>(c)], ymean(c), 1e-6);
  // Decision of the first sample: z_0 . w + mean y.
  std::vector<double> out(3);
  r.decision(d.x.data(), out.data());
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[static_cast<std::size_t>(c)], (z.row(0) * w.col(c))(0) + ymean(c), 1e-4);
}

TEST(Ridge, PenaltySearchFindsAGoodPenaltyAndTheFitClassifiesSeparableData) {
  const Data clean = make(60, 200, 2, 0.3);
  RidgeSearch search;
  const RidgeClassifier r = fit_ridge_cv(clean.x, clean.n, clean.p, clean.labels, 3, clean.groups, {}, &search);
  ASSERT_EQ(search.alphas.size(), 10u);
  EXPECT_DOUBLE_EQ(r.alpha, search.chosen);
  EXPECT_GT(*std::max_element(search.group_accuracy.begin(), search.group_accuracy.end()), 0.95);
  std::vector<double> out(3);
  int right = 0;
  for (int i = 0; i < clean.n; ++i) {
    r.decision(clean.x.data() + static_cast<std::size_t>(i * clean.p), out.data());
    right += std::max_element(out.begin(), out.end()) - out.begin() == clean.labels[static_cast<std::size_t>(i)];
  }
  EXPECT_EQ(right, clean.n);
  // Same input, same fit.
  const RidgeClassifier again = fit_ridge_cv(clean.x, clean.n, clean.p, clean.labels, 3, clean.groups, {});
  EXPECT_EQ(again.weights, r.weights);
  RidgeSettings bad;
  bad.alphas = {-1};
  EXPECT_THROW(fit_ridge_cv(clean.x, clean.n, clean.p, clean.labels, 3, clean.groups, bad), std::exception);
}

}  // namespace
}  // namespace motiongen::recognition
