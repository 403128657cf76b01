// summary.json's "nested" object and the candidate table of a nested run.
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "eval/split_stats.h"
#include "motiongen/eval/nested_eval.h"

namespace motiongen::eval {
namespace {

// Pooled share over splits: the confusion matrix's diagonal (accepted and right) over all clips.
double pooled_accuracy(const NestedMethod& m) {
  double right = 0, all = 0;
  for (std::size_t t = 0; t < m.confusion.size(); ++t)
    for (std::size_t p = 0; p < m.confusion[t].size(); ++p) {
      all += m.confusion[t][p];
      if (p == t) right += m.confusion[t][p];
    }
  return all > 0 ? right / all : 0;
}
double pooled_rejected(const NestedMethod& m) {
  double rej = 0, all = 0;
  for (const auto& row : m.confusion) {
    for (int v : row) all += v;
    rej += row.back();
  }
  return all > 0 ? rej / all : 0;
}

}  // namespace

std::string nested_json(const NestedReport& r) {
  nlohmann::json j;
  j["protocol"] =
      "nested: every setting and the method chosen by inner cross-validation on each outer split's training clips; "
      "outer test clips scored once";
  j["grid"] = r.grid;
  j["styles"] = r.styles;
  j["seconds"] = r.seconds;
  nlohmann::json folds = nlohmann::json::array();
  for (const NestedFold& f : r.folds) {
    nlohmann::json c = nlohmann::json::array();
    for (std::size_t i = 0; i < f.labels.size(); ++i) {
      nlohmann::json row{{"candidate", f.labels[i]},
                         {"inner_named_right", f.inner_accuracy[i]},
                         {"inner_accepted_and_right", f.inner_accepted_right[i]},
                         {"inner_seconds", f.inner_seconds[i]}};
      if (!f.inner_error[i].empty()) row["left_out"] = f.inner_error[i];
      c.push_back(row);
    }
    folds.push_back({{"split", f.split},
                     {"inner_folds", f.inner_rule},
                     {"chosen", f.chosen},
                     {"limits", f.limits_basis},
                     {"candidates", c}});
  }
  j["outer_splits"] = folds;
  nlohmann::json methods = nlohmann::json::array();
  for (const NestedMethod& m : r.methods) {
    nlohmann::json o{{"method", m.name},
                     {"chosen_per_split", m.chosen},
                     {"accuracy_per_split", m.accuracy},
                     {"accuracy_mean", mean(m.accuracy)},
                     {"accuracy_sd", sd(m.accuracy)},
                     {"accuracy_pooled", pooled_accuracy(m)},
                     {"closed_set_mean", mean(m.closed_set)},
                     {"known_rejected_mean", mean(m.false_reject)},
                     {"known_rejected_pooled", pooled_rejected(m)},
                     {"train_seconds_mean", mean(m.train_seconds)},
                     {"confusion", m.confusion}};
    if (!m.auroc.empty()) {
      o["unknown_rejected_mean"] = mean(m.unknown_reject);
      o["auroc_mean"] = mean(m.auroc);
      o["unknown_rejected_at_5pct_known_mean"] = mean(m.unknown_reject_at_5);
    }
    methods.push_back(o);
  }
  j["methods"] = methods;
  if (!r.open_set.empty()) {
    nlohmann::json runs = nlohmann::json::array();
    std::vector<double> au, ur, fr, u5;
    for (const NestedOpenSet& o : r.open_set) {
      runs.push_back({{"left_out", o.left_out},
                      {"held_out_subject", o.held_out_subject},
                      {"chosen", o.chosen},
                      {"unknown_clips", o.unknown_clips},
                      {"known_clips", o.known_clips},
                      {"unknown_rejected", o.unknown_reject},
                      {"known_rejected", o.false_reject},
                      {"auroc", o.auroc},
                      {"unknown_rejected_at_5pct_known", o.unknown_reject_at_5}});
      au.push_back(o.auroc);
      ur.push_back(o.unknown_reject);
      fr.push_back(o.false_reject);
      u5.push_back(o.unknown_reject_at_5);
    }
    j["open_set"] = {{"runs", runs},
                     {"auroc_mean", mean(au)},
                     {"auroc_pooled", r.pooled_open_set_auroc},
                     {"unknown_rejected_mean", mean(ur)},
                     {"known_rejected_mean", mean(fr)},
                     {"unknown_rejected_at_5pct_known_mean", mean(u5)}};
  }
  return j.dump();
}

std::string nested_candidates_csv(const NestedReport& r) {
  std::ostringstream o;
  o << "split,candidate,inner_named_right,inner_accepted_and_right,inner_seconds,chosen\n";
  for (const NestedFold& f : r.folds)
    for (std::size_t i = 0; i < f.labels.size(); ++i)
      o << '"' << f.split << "\",\"" << f.labels[i] << "\"," << f.inner_accuracy[i] << ',' << f.inner_accepted_right[i]
        << ',' << f.inner_seconds[i] << ',' << (f.labels[i] == f.chosen ? 1 : 0) << '\n';
  return o.str();
}

}  // namespace motiongen::eval
