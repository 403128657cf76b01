#include "motiongen/eval/svm_baseline.h"

#include <libsvm/svm.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "motiongen/mocap/error.h"

namespace motiongen::eval {

std::vector<double> fixed_length_vector(const Clip& clip, int frames) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(frames) * static_cast<std::size_t>(clip.channels()));
  for (int k = 0; k < frames; ++k) {
    const double s = frames == 1 ? 0.0 : k * (clip.frames() - 1.0) / (frames - 1.0);
    const int i0 = static_cast<int>(std::floor(s));
    const int i1 = std::min(clip.frames() - 1, i0 + 1);
    const double w = s - i0;
    for (int c = 0; c < clip.channels(); ++c) out.push_back((1 - w) * clip.at(i0, c) + w * clip.at(i1, c));
  }
  return out;
}

namespace {

void quiet(const char*) {}

struct Nodes {
  std::vector<std::vector<svm_node>> rows;
  std::vector<svm_node*> ptrs;
  void add(const std::vector<double>& v) {
    std::vector<svm_node> r;
    r.reserve(v.size() + 1);
    for (std::size_t i = 0; i < v.size(); ++i) r.push_back({static_cast<int>(i) + 1, v[i]});
    r.push_back({-1, 0});
    rows.push_back(std::move(r));
  }
  void finish() {
    ptrs.clear();
    for (auto& r : rows) ptrs.push_back(r.data());
  }
};

svm_parameter params(double c, double gamma) {
  svm_parameter p{};
  p.svm_type = C_SVC;
  p.kernel_type = RBF;
  p.gamma = gamma;
  p.C = c;
  p.cache_size = 100;
  p.eps = 1e-3;
  p.shrinking = 1;
  p.probability = 0;
  return p;
}

}  // namespace

std::vector<int> SvmBaseline::fit_predict(const std::vector<const Clip*>& train, const std::vector<int>& labels,
                                          const std::vector<const Clip*>& test) const {
  if (train.empty()) throw Error("SVM baseline without training clips");
  svm_set_print_string_function(&quiet);
  Nodes nodes;
  for (const Clip* c : train) nodes.add(fixed_length_vector(*c, frames));
  nodes.finish();
  std::vector<double> y(labels.begin(), labels.end());
  svm_problem prob{};
  prob.l = static_cast<int>(train.size());
  prob.y = y.data();
  prob.x = nodes.ptrs.data();
  const double dim = static_cast<double>(nodes.rows[0].size() - 1);
  // Grid search by 3-fold cross validation on the training side.
  double best_acc = -1, best_c = 1, best_g = 1 / dim;
  std::vector<double> target(train.size());
  for (double c : {1.0, 10.0, 100.0, 1000.0}) {
    for (double gs : {0.1, 0.3, 1.0, 3.0, 10.0}) {
      const double g = gs / dim;
      svm_parameter p = params(c, g);
      if (svm_check_parameter(&prob, &p) != nullptr) continue;
      svm_cross_validation(&prob, &p, std::min(3, prob.l), target.data());
      int ok = 0;
      for (std::size_t i = 0; i < train.size(); ++i) ok += static_cast<int>(target[i]) == labels[i] ? 1 : 0;
      if (ok > best_acc) {
        best_acc = ok;
        best_c = c;
        best_g = g;
      }
    }
  }
  svm_parameter p = params(best_c, best_g);
  svm_model* model = svm_train(&prob, &p);
  std::vector<int> out;
  for (const Clip* c : test) {
    Nodes q;
    q.add(fixed_length_vector(*c, frames));
    out.push_back(static_cast<int>(svm_predict(model, q.rows[0].data())));
  }
  svm_free_and_destroy_model(&model);
  return out;
}

}  // namespace motiongen::eval
