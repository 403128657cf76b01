// Nested evaluation: inner selection per outer split, outer test scored once.
#include "motiongen/eval/nested_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "motiongen/eval/svm_baseline.h"
#include "motiongen/mocap/error.h"
#include "motiongen/recognition/limits.h"

namespace motiongen::eval {
namespace {

using recognition::MethodKind;

const std::vector<MethodKind>& kinds() {
  static const std::vector<MethodKind> k{MethodKind::paper, MethodKind::voter, MethodKind::knn_dtw,
                                         MethodKind::minirocket, MethodKind::ensemble};
  return k;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<discriminator::TrainingClip> training_clips(const std::vector<DatasetClip>& known,
                                                        const std::vector<int>& idx) {
  std::vector<discriminator::TrainingClip> out;
  for (int i : idx) {
    const DatasetClip& c = known[static_cast<std::size_t>(i)];
    out.push_back({c.row->path, c.row->subject, c.row->style, c.clip});
  }
  return out;
}

std::vector<std::string> present_styles(const std::vector<discriminator::TrainingClip>& train,
                                        const std::vector<std::string>& styles) {
  std::vector<std::string> present;
  for (const std::string& s : styles)
    if (std::any_of(train.begin(), train.end(), [&](const auto& t) { return t.style == s; })) present.push_back(s);
  return present;
}

// Share of `negatives` below the 5 % quantile of `positives` (the limit that
// rejects 5 % of the known clips).
double rejected_at_5(const std::vector<double>& positives, const std::vector<double>& negatives) {
  if (positives.empty() || negatives.empty()) return 0;
  const double t = recognition::quantile(positives, 0.05);
  return static_cast<double>(std::count_if(negatives.begin(), negatives.end(), [&](double v) { return v < t; })) /
         static_cast<double>(negatives.size());
}

// Scores of the outer test and unknown clips by one trained method with its
// limits, into `m` (one more split).
void score_outer(const recognition::Method& method, const recognition::RejectionLimits& limits,
                 const std::vector<DatasetClip>& known, const std::vector<int>& test,
                 const std::vector<DatasetClip>& unknown, const std::map<std::string, int>& sidx, int S,
                 NestedMethod& m) {
  int right = 0, closed = 0, rejected = 0;
  std::vector<double> known_margin, unknown_margin;
  for (int i : test) {
    const DatasetClip& c = known[static_cast<std::size_t>(i)];
    const int truth = sidx.at(c.row->style);
    const recognition::Scores s = method.score(c.clip);
    const int named = sidx.at(method.styles()[static_cast<std::size_t>(s.style)]);
    const bool accepted = limits.accepts(s);
    known_margin.push_back(limits.margin(s));
    closed += named == truth ? 1 : 0;
    right += accepted && named == truth ? 1 : 0;
    rejected += accepted ? 0 : 1;
    ++m.confusion[static_cast<std::size_t>(truth)]
                 [accepted ? static_cast<std::size_t>(named) : static_cast<std::size_t>(S)];
  }
  int unknown_rejected = 0;
  for (const DatasetClip& u : unknown) {
    const recognition::Scores s = method.score(u.clip);
    unknown_margin.push_back(limits.margin(s));
    unknown_rejected += limits.accepts(s) ? 0 : 1;
  }
  const double n = std::max<double>(1.0, static_cast<double>(test.size()));
  m.accuracy.push_back(right / n);
  m.closed_set.push_back(closed / n);
  m.false_reject.push_back(rejected / n);
  if (!unknown.empty()) {
    m.unknown_reject.push_back(unknown_rejected / static_cast<double>(unknown.size()));
    m.auroc.push_back(recognition::auroc(known_margin, unknown_margin));
    m.unknown_reject_at_5.push_back(rejected_at_5(known_margin, unknown_margin));
  }
}

std::string percent(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", 100 * v);
  return b;
}

}  // namespace

NestedReport evaluate_nested(const std::vector<DatasetClip>& known, const std::vector<DatasetClip>& unknown,
                             const std::vector<std::string>& styles, const std::vector<Split>& splits,
                             const NestedSettings& settings, const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  NestedReport rep;
  rep.styles = styles;
  const int S = static_cast<int>(styles.size());
  std::map<std::string, int> sidx;
  for (int i = 0; i < S; ++i) sidx[styles[static_cast<std::size_t>(i)]] = i;
  const std::vector<recognition::MethodSpec> grid =
      settings.candidates.empty() ? recognition::named_grid(settings.grid, settings.base) : settings.candidates;
  for (const auto& g : grid) rep.grid.push_back(g.label());
  auto new_method = [&](const std::string& name) {
    NestedMethod m;
    m.name = name;
    m.confusion.assign(static_cast<std::size_t>(S), std::vector<int>(static_cast<std::size_t>(S) + 1, 0));
    return m;
  };
  rep.methods.push_back(new_method("auto"));
  for (MethodKind k : kinds())
    if (std::any_of(grid.begin(), grid.end(), [&](const auto& g) { return g.kind == k; }))
      rep.methods.push_back(new_method(recognition::method_kind_name(k)));
  if (settings.svm_baseline) rep.methods.push_back(new_method("svm"));
  for (const Split& sp : splits) {
    const std::vector<discriminator::TrainingClip> train = training_clips(known, sp.train);
    const std::vector<std::string> present = present_styles(train, styles);
    if (present.size() < 2) continue;
    std::vector<DatasetClip> unknown_here = unknown;
    std::vector<int> test;
    for (int i : sp.test) {
      if (std::find(present.begin(), present.end(), known[static_cast<std::size_t>(i)].row->style) != present.end())
        test.push_back(i);
      else
        unknown_here.push_back(known[static_cast<std::size_t>(i)]);  // a style this split cannot know
    }
    rep.splits.push_back(sp.name);
    if (log) log(sp.name + ": choosing among " + std::to_string(grid.size()) + " candidates on the training side");
    const recognition::InnerFolds folds = recognition::inner_folds(train, present, settings.seed);
    const recognition::Selection sel = recognition::select_method(
        grid, train, present, folds, settings.target_false_reject, settings.threads,
        [&](const std::string& s) {
          if (log) log("  " + s);
        },
        settings.trainer);
    NestedFold nf;
    nf.split = sp.name;
    nf.inner_rule = folds.rule;
    for (const auto& c : sel.candidates) {
      nf.labels.push_back(c.spec.label());
      nf.inner_accuracy.push_back(c.oof.empty() ? -1 : c.accuracy);
      nf.inner_accepted_right.push_back(c.oof.empty() ? -1 : c.accepted_right);
      nf.inner_seconds.push_back(c.seconds);
      nf.inner_error.push_back(c.error);
    }
    nf.chosen = sel.winner().spec.label();
    nf.limits_basis = sel.limits.basis;
    rep.folds.push_back(nf);
    rep.chosen_specs.push_back(sel.winner().spec);
    // Each kind's own inner winner, trained on the whole outer training side.
    for (NestedMethod& m : rep.methods) {
      if (m.name == "svm" || m.name == "auto") continue;
      const int idx = sel.best_of(recognition::method_kind_from_name(m.name));
      if (idx < 0) continue;
      const recognition::CandidateScore& c = sel.candidates[static_cast<std::size_t>(idx)];
      const auto t1 = std::chrono::steady_clock::now();
      const auto method = recognition::train_with(settings.trainer, c.spec, train, present, settings.threads);
      m.train_seconds.push_back(seconds_since(t1));
      m.chosen.push_back(c.spec.label());
      const recognition::RejectionLimits limits =
          recognition::fit_limits(c.oof, sel.truth, static_cast<int>(present.size()), settings.target_false_reject);
      score_outer(*method, limits, known, test, unknown_here, sidx, S, m);
      if (idx == sel.chosen) {  // the overall choice: the same clips scored again into its row
        NestedMethod& a = rep.methods[0];
        a.chosen.push_back(c.spec.label());
        a.train_seconds.push_back(m.train_seconds.back());
        score_outer(*method, limits, known, test, unknown_here, sidx, S, a);
      }
    }
    if (settings.svm_baseline) {  // RBF-SVM on the default features (closed set).
      NestedMethod& m = rep.methods.back();
      recognition::MethodSpec base;
      base.settings = settings.base;
      const recognition::FeatureSet fs = recognition::training_feature_set(base, train, present);
      std::vector<const Clip*> tr;
      for (const Clip& c : fs.clips) tr.push_back(&c);
      std::vector<Clip> te;
      for (int i : test) te.push_back(discriminator::model_features(fs.shell, known[static_cast<std::size_t>(i)].clip));
      std::vector<const Clip*> tp;
      for (const Clip& c : te) tp.push_back(&c);
      const auto t1 = std::chrono::steady_clock::now();
      const std::vector<int> pred = SvmBaseline{}.fit_predict(tr, fs.style, tp);
      m.train_seconds.push_back(seconds_since(t1));
      int right = 0;
      for (std::size_t k = 0; k < test.size(); ++k) {
        const int truth = sidx.at(known[static_cast<std::size_t>(test[k])].row->style);
        const int named = sidx.at(present[static_cast<std::size_t>(pred[k])]);
        right += named == truth ? 1 : 0;
        ++m.confusion[static_cast<std::size_t>(truth)][static_cast<std::size_t>(named)];
      }
      const double n = std::max<double>(1.0, static_cast<double>(test.size()));
      m.chosen.push_back("svm (C and gamma by 3-fold CV)");
      m.accuracy.push_back(right / n);
      m.closed_set.push_back(right / n);
      m.false_reject.push_back(0);
    }
    if (log) {
      std::ostringstream o;
      o << sp.name << ": chose " << nf.chosen << " (" << folds.rule << ");";
      for (const NestedMethod& m : rep.methods)
        if (!m.accuracy.empty() && m.accuracy.size() == rep.splits.size())
          o << " " << m.name << " " << percent(m.accuracy.back());
      log(o.str());
    }
  }
  rep.seconds = seconds_since(t0);
  return rep;
}

void nested_open_set(const std::vector<DatasetClip>& known, const std::vector<std::string>& styles,
                     const std::vector<std::string>& subjects, const NestedSettings& settings, NestedReport& report,
                     const Log& log) {
  if (subjects.empty()) return;
  std::vector<double> all_known, all_unknown;
  for (std::size_t k = 0; k < styles.size(); ++k) {
    const std::string& left = styles[k];
    const std::string& subject = subjects[k % subjects.size()];
    const std::string split = "hold out subject " + subject;
    const auto it = std::find(report.splits.begin(), report.splits.end(), split);
    if (it == report.splits.end()) continue;
    const recognition::MethodSpec spec = report.chosen_specs[static_cast<std::size_t>(it - report.splits.begin())];
    std::vector<int> tr, te, un;
    for (std::size_t i = 0; i < known.size(); ++i) {
      const auto& row = *known[i].row;
      if (row.style == left)
        un.push_back(static_cast<int>(i));
      else
        (row.subject == subject ? te : tr).push_back(static_cast<int>(i));
    }
    const std::vector<discriminator::TrainingClip> train = training_clips(known, tr);
    std::vector<std::string> rest;  // the other styles the manifest has clips of
    for (const std::string& s : present_styles(train, styles))
      if (s != left) rest.push_back(s);
    if (un.empty() || rest.size() < 2) continue;
    const recognition::InnerFolds folds = recognition::inner_folds(train, rest, settings.seed);
    const recognition::Selection sel = recognition::select_method(
        {spec}, train, rest, folds, settings.target_false_reject, settings.threads, {}, settings.trainer);
    const auto method = recognition::train_with(settings.trainer, sel.winner().spec, train, rest, settings.threads);
    NestedOpenSet run;
    run.left_out = left;
    run.held_out_subject = subject;
    run.chosen = sel.winner().spec.label();
    int rejected = 0, unknown_rejected = 0;
    for (int i : te) {
      const recognition::Scores s = method->score(known[static_cast<std::size_t>(i)].clip);
      run.known_margin.push_back(sel.limits.margin(s));
      rejected += sel.limits.accepts(s) ? 0 : 1;
    }
    for (int i : un) {
      const recognition::Scores s = method->score(known[static_cast<std::size_t>(i)].clip);
      run.unknown_margin.push_back(sel.limits.margin(s));
      unknown_rejected += sel.limits.accepts(s) ? 0 : 1;
    }
    run.known_clips = static_cast<int>(te.size());
    run.unknown_clips = static_cast<int>(un.size());
    run.false_reject = te.empty() ? 0 : static_cast<double>(rejected) / static_cast<double>(te.size());
    run.unknown_reject = un.empty() ? 0 : static_cast<double>(unknown_rejected) / static_cast<double>(un.size());
    run.auroc = recognition::auroc(run.known_margin, run.unknown_margin);
    run.unknown_reject_at_5 = rejected_at_5(run.known_margin, run.unknown_margin);
    all_known.insert(all_known.end(), run.known_margin.begin(), run.known_margin.end());
    all_unknown.insert(all_unknown.end(), run.unknown_margin.begin(), run.unknown_margin.end());
    if (log)
      log("open set, " + left + " left out (" + subject + " held out, " + run.chosen + "): unknown rejected " +
          percent(run.unknown_reject) + ", known rejected " + percent(run.false_reject) + ", AUROC " +
          std::to_string(run.auroc).substr(0, 5));
    report.open_set.push_back(std::move(run));
  }
  report.pooled_open_set_auroc = recognition::auroc(all_known, all_unknown);
}

}  // namespace motiongen::eval
