// The ridge classifier in the dual, through Eigen's symmetric eigensolver.
#include "motiongen/recognition/ridge.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

#include "motiongen/mocap/error.h"

namespace motiongen::recognition {

std::vector<double> RidgeSettings::default_alphas() {
  std::vector<double> a;
  for (int i = 0; i < 10; ++i) a.push_back(std::pow(10.0, -3.0 + 6.0 * i / 9.0));
  return a;
}

void RidgeSettings::validate() const {
  if (alphas.empty()) throw Error("the ridge classifier needs at least one penalty");
  for (double a : alphas)
    if (!(a > 0) || !std::isfinite(a)) throw Error("ridge penalties must be positive and finite");
  if (folds < 2) throw Error("the ridge penalty search needs at least 2 folds");
}

void RidgeClassifier::decision(const float* x, double* out) const {
  for (int c = 0; c < classes; ++c) out[c] = intercept[static_cast<std::size_t>(c)];
  for (int j = 0; j < features; ++j) {
    const double z = (x[j] - mean[static_cast<std::size_t>(j)]) * inv_norm[static_cast<std::size_t>(j)];
    if (z == 0) continue;
    const float* w = weights.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(classes);
    for (int c = 0; c < classes; ++c) out[c] += z * w[c];
  }
}

namespace {

using Mat = Eigen::MatrixXd;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The standardised rows `rows` of x, with their centre and scale.
struct Standardised {
  RowMat z;
  Eigen::VectorXd mean, inv_norm;
};

Standardised standardise(const std::vector<float>& x, int p, const std::vector<int>& rows) {
  Standardised s;
  const auto n = static_cast<Eigen::Index>(rows.size());
  s.z.resize(n, p);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int j = 0; j < p; ++j)
      s.z(i, j) = x[static_cast<std::size_t>(rows[static_cast<std::size_t>(i)]) * static_cast<std::size_t>(p) +
                    static_cast<std::size_t>(j)];
  s.mean = s.z.colwise().mean().transpose();
  s.z.rowwise() -= s.mean.transpose();
  s.inv_norm = s.z.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < p; ++j) s.inv_norm(j) = s.inv_norm(j) > 1e-12 ? 1.0 / s.inv_norm(j) : 0.0;
  s.z = s.z * s.inv_norm.asDiagonal();
  return s;
}

Mat targets(const std::vector<int>& labels, const std::vector<int>& rows, int classes) {
  Mat y = Mat::Constant(static_cast<Eigen::Index>(rows.size()), classes, -1.0);
  for (std::size_t i = 0; i < rows.size(); ++i)
    y(static_cast<Eigen::Index>(i), labels[static_cast<std::size_t>(rows[i])]) = 1.0;
  return y;
}

void check(const std::vector<float>& x, int n, int p, const std::vector<int>& labels, int classes) {
  if (n < 1 || p < 1 || x.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(p))
    throw Error("the ridge classifier needs n x p features");
  if (labels.size() != static_cast<std::size_t>(n)) throw Error("the ridge classifier needs one label per sample");
  for (int l : labels)
    if (l < 0 || l >= classes) throw Error("a ridge label is out of range");
}

}  // namespace

RidgeClassifier fit_ridge(const std::vector<float>& x, int n, int p, const std::vector<int>& labels, int classes,
                          double alpha) {
  check(x, n, p, labels, classes);
  std::vector<int> rows(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) rows[static_cast<std::size_t>(i)] = i;
  const Standardised s = standardise(x, p, rows);
  const Mat y = targets(labels, rows, classes);
  const Eigen::RowVectorXd ymean = y.colwise().mean();
  const Mat yc = y.rowwise() - ymean;
  Mat k = s.z * s.z.transpose();
  k.diagonal().array() += alpha;
  const Mat dual = k.ldlt().solve(yc);
  const Mat w = s.z.transpose() * dual;  // p x classes
  RidgeClassifier r;
  r.features = p;
  r.classes = classes;
  r.alpha = alpha;
  r.mean.resize(static_cast<std::size_t>(p));
  r.inv_norm.resize(static_cast<std::size_t>(p));
  r.weights.resize(static_cast<std::size_t>(p) * static_cast<std::size_t>(classes));
  for (int j = 0; j < p; ++j) {
    r.mean[static_cast<std::size_t>(j)] = static_cast<float>(s.mean(j));
    r.inv_norm[static_cast<std::size_t>(j)] = static_cast<float>(s.inv_norm(j));
    for (int c = 0; c < classes; ++c)
      r.weights[static_cast<std::size_t>(j) * static_cast<std::size_t>(classes) + static_cast<std::size_t>(c)] =
          static_cast<float>(w(j, c));
  }
  for (int c = 0; c < classes; ++c) r.intercept.push_back(static_cast<float>(ymean(c)));
  return r;
}

RidgeClassifier fit_ridge_cv(const std::vector<float>& x, int n, int p, const std::vector<int>& labels, int classes,
                             const std::vector<int>& groups, const RidgeSettings& settings, RidgeSearch* search) {
  settings.validate();
  check(x, n, p, labels, classes);
  if (groups.size() != static_cast<std::size_t>(n)) throw Error("the ridge search needs one group per sample");
  // Groups in order of first appearance, dealt round-robin into folds.
  std::map<int, int> fold_of_group;
  for (int g : groups)
    if (!fold_of_group.count(g)) fold_of_group[g] = 0;
  const int group_count = static_cast<int>(fold_of_group.size());
  const int folds = std::min(settings.folds, group_count);
  const std::size_t A = settings.alphas.size();
  std::vector<double> correct(A, 0), sq(A, 0);
  if (folds >= 2) {
    int next = 0;
    for (int g : groups) {
      auto it = fold_of_group.find(g);
      if (it->second == 0) it->second = 1 + (next++ % folds);
    }
    for (int f = 1; f <= folds; ++f) {
      std::vector<int> tr, va;
      for (int i = 0; i < n; ++i) (fold_of_group[groups[static_cast<std::size_t>(i)]] == f ? va : tr).push_back(i);
      if (tr.empty() || va.empty()) continue;
      const Standardised s = standardise(x, p, tr);
      const Mat y = targets(labels, tr, classes);
      const Eigen::RowVectorXd ymean = y.colwise().mean();
      const Eigen::SelfAdjointEigenSolver<Mat> eig(s.z * s.z.transpose());
      RowMat zv(static_cast<Eigen::Index>(va.size()), p);
      for (std::size_t i = 0; i < va.size(); ++i)
        for (int j = 0; j < p; ++j)
          zv(static_cast<Eigen::Index>(i), j) =
              (x[static_cast<std::size_t>(va[i]) * static_cast<std::size_t>(p) + static_cast<std::size_t>(j)] -
               s.mean(j)) *
              s.inv_norm(j);
      const Mat m = zv * s.z.transpose() * eig.eigenvectors();               // nv x ntr
      const Mat b = eig.eigenvectors().transpose() * (y.rowwise() - ymean);  // ntr x classes
      for (std::size_t a = 0; a < A; ++a) {
        const Eigen::VectorXd inv = (eig.eigenvalues().array().max(0.0) + settings.alphas[a]).inverse();
        const Mat d = (m * inv.asDiagonal() * b).rowwise() + ymean;
        std::map<int, std::vector<double>> per_group;
        for (std::size_t i = 0; i < va.size(); ++i) {
          auto& acc = per_group[groups[static_cast<std::size_t>(va[i])]];
          acc.resize(static_cast<std::size_t>(classes) + 1, 0.0);
          const int truth = labels[static_cast<std::size_t>(va[i])];
          for (int c = 0; c < classes; ++c) {
            const double di = d(static_cast<Eigen::Index>(i), c);
            acc[static_cast<std::size_t>(c)] += di;
            const double t = c == truth ? 1.0 : -1.0;
            sq[a] += (di - t) * (di - t);
          }
          acc[static_cast<std::size_t>(classes)] = truth;
        }
        for (const auto& [g, acc] : per_group) {
          const auto best = std::max_element(acc.begin(), acc.begin() + classes) - acc.begin();
          correct[a] += static_cast<int>(best) == static_cast<int>(acc[static_cast<std::size_t>(classes)]) ? 1 : 0;
        }
      }
    }
  }
  std::size_t chosen = A - 1;
  for (std::size_t a = A; a-- > 0;)
    if (correct[a] > correct[chosen] || (correct[a] == correct[chosen] && sq[a] < sq[chosen] - 1e-9)) chosen = a;
  if (search) {
    search->alphas = settings.alphas;
    search->group_accuracy.clear();
    for (double c : correct) search->group_accuracy.push_back(group_count > 0 ? c / group_count : 0.0);
    search->squared_error = sq;
    search->chosen = settings.alphas[chosen];
  }
  return fit_ridge(x, n, p, labels, classes, settings.alphas[chosen]);
}

}  // namespace motiongen::recognition
