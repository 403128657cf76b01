#include "motiongen/eval/discriminator_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>

#include "eval/split_stats.h"
#include "motiongen/dtw/dtw.h"
#include "motiongen/eval/svm_baseline.h"
#include "motiongen/mocap/error.h"

namespace motiongen::eval {

std::vector<Split> random_splits(const std::vector<DatasetClip>& known, const std::vector<std::string>& styles,
                                 int repeats, unsigned seed, double train_fraction) {
  std::vector<Split> out;
  for (int r = 0; r < repeats; ++r) {
    std::mt19937 rng(seed + static_cast<unsigned>(r));
    Split s;
    s.name = "random split " + std::to_string(r);
    for (const std::string& style : styles) {
      std::vector<int> idx;
      for (std::size_t i = 0; i < known.size(); ++i)
        if (known[i].row->style == style) idx.push_back(static_cast<int>(i));
      std::shuffle(idx.begin(), idx.end(), rng);
      const std::size_t ntrain = std::max<std::size_t>(
          1, std::min(idx.size() - 1, static_cast<std::size_t>(std::lround(train_fraction * idx.size()))));
      for (std::size_t k = 0; k < idx.size(); ++k) (k < ntrain ? s.train : s.test).push_back(idx[k]);
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<Split> leave_one_subject_out(const std::vector<DatasetClip>& known,
                                         const std::vector<std::string>& subjects) {
  std::vector<Split> out;
  for (const std::string& subj : subjects) {
    Split s;
    s.name = "hold out subject " + subj;
    for (std::size_t i = 0; i < known.size(); ++i)
      (known[i].row->subject == subj ? s.test : s.train).push_back(static_cast<int>(i));
    if (!s.test.empty() && !s.train.empty()) out.push_back(std::move(s));
  }
  return out;
}

namespace {

Decision decision(const std::string& split, const DatasetClip& c, bool known, const discriminator::Model& model,
                  const discriminator::Recognition& r) {
  Decision d{split,
             c.row->path,
             c.row->style,
             known,
             model.styles[static_cast<std::size_t>(r.nearest)],
             r.nearest_distance,
             r.nearest_agreement,
             r.novelty,
             model.novelty_limit,
             r.accepted_calibrated,
             model.styles,
             r.style_distance,
             {}};
  const double cells = static_cast<double>(model.crucial_channels.size()) * r.windows;
  for (int v : r.votes) d.style_share.push_back(cells > 0 ? v / cells : 0.0);
  return d;
}

// 1-NN-DTW on all feature DOF: every test window takes the label of its
// nearest training window (sum of per-DOF banded DTW); a clip takes the
// majority of its windows. It never rejects (closed set).
int nn_dtw_label(const discriminator::Model& model, const std::vector<Clip>& train_feats,
                 const std::vector<int>& train_style, const Clip& test_feat, int styles) {
  const auto test_windows = windows(test_feat, model.settings.window, model.settings.stride);
  std::vector<int> votes(static_cast<std::size_t>(styles), 0);
  const int C = test_feat.channels();
  std::vector<std::vector<float>> tw;  // channel-major per window
  auto channel_major = [&](const ClipView& v) {
    std::vector<float> out(static_cast<std::size_t>(v.frames) * static_cast<std::size_t>(C));
    for (int t = 0; t < v.frames; ++t)
      for (int c = 0; c < C; ++c)
        out[static_cast<std::size_t>(c) * static_cast<std::size_t>(v.frames) + static_cast<std::size_t>(t)] =
            v.at(t, c);
    return out;
  };
  std::vector<std::vector<float>> refs;
  std::vector<int> ref_style, ref_len;
  for (std::size_t i = 0; i < train_feats.size(); ++i)
    for (const ClipView& v : windows(train_feats[i], model.settings.window, model.settings.stride)) {
      refs.push_back(channel_major(v));
      ref_style.push_back(train_style[i]);
      ref_len.push_back(v.frames);
    }
  std::vector<dtw::Pair> pairs;
  std::vector<float> out;
  for (const ClipView& v : test_windows) {
    const auto q = channel_major(v);
    pairs.clear();
    for (std::size_t r = 0; r < refs.size(); ++r)
      for (int c = 0; c < C; ++c)
        pairs.push_back({q.data() + static_cast<std::size_t>(c) * static_cast<std::size_t>(v.frames), v.frames,
                         refs[r].data() + static_cast<std::size_t>(c) * static_cast<std::size_t>(ref_len[r]),
                         ref_len[r]});
    out.resize(pairs.size());
    dtw::batch_distances(pairs, model.settings.band(), out.data(), model.settings.threads);
    double best = 1e300;
    int label = 0;
    for (std::size_t r = 0; r < refs.size(); ++r) {
      double sum = 0;
      for (int c = 0; c < C; ++c) sum += out[r * static_cast<std::size_t>(C) + static_cast<std::size_t>(c)];
      if (sum < best) {
        best = sum;
        label = ref_style[r];
      }
    }
    ++votes[static_cast<std::size_t>(label)];
  }
  return static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
}

}  // namespace

DiscriminatorReport evaluate_discriminator(const std::vector<DatasetClip>& known,
                                           const std::vector<DatasetClip>& unknown,
                                           const std::vector<std::string>& styles, const std::vector<Split>& splits,
                                           const discriminator::Settings& settings, const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  DiscriminatorReport rep;
  rep.styles = styles;
  const int S = static_cast<int>(styles.size());
  std::map<std::string, int> sidx;
  for (int i = 0; i < S; ++i) sidx[styles[static_cast<std::size_t>(i)]] = i;
  rep.methods = {{"discriminator_paper", {}, {}, {}, {}},
                 {"discriminator_calibrated", {}, {}, {}, {}},
                 {"nn_dtw", {}, {}, {}, {}},
                 {"discriminator_closed_set", {}, {}, {}, {}},
                 {"svm", {}, {}, {}, {}}};
  for (auto& m : rep.methods)
    m.confusion.assign(static_cast<std::size_t>(S), std::vector<int>(static_cast<std::size_t>(S) + 1, 0));
  for (const Split& sp : splits) {
    rep.splits.push_back(sp.name);
    std::vector<discriminator::TrainingClip> train;
    for (int i : sp.train) {
      const DatasetClip& c = known[static_cast<std::size_t>(i)];
      train.push_back({c.row->path, c.row->subject, c.row->style, c.clip});
    }
    // Styles present on the training side of this split.
    std::vector<std::string> present;
    for (const std::string& s : styles)
      if (std::any_of(train.begin(), train.end(), [&](const discriminator::TrainingClip& t) { return t.style == s; }))
        present.push_back(s);
    if (present.size() < 2) continue;
    const discriminator::Model model = discriminator::train(train, present, settings);
    if (rep.crucial_joints.empty()) {
      rep.crucial_joints = model.crucial_joints;
      rep.crucial_rule = model.diagnostics.crucial_rule;
      rep.first_model = model;
    }
    std::vector<Clip> train_feats;
    std::vector<int> train_style;
    for (const auto& t : train) {
      train_feats.push_back(discriminator::model_features(model, t.clip));
      train_style.push_back(sidx[t.style]);
    }
    int correct[5] = {0, 0, 0, 0, 0}, rejected[5] = {0, 0, 0, 0, 0};
    // RBF-SVM on the same split (closed set), features as the model sees them.
    std::vector<Clip> test_feats;
    for (int i : sp.test)
      test_feats.push_back(discriminator::model_features(model, known[static_cast<std::size_t>(i)].clip));
    std::vector<const Clip*> svm_train, svm_test;
    for (const Clip& c : train_feats) svm_train.push_back(&c);
    for (const Clip& c : test_feats) svm_test.push_back(&c);
    const std::vector<int> svm_pred = SvmBaseline{}.fit_predict(svm_train, train_style, svm_test);
    std::size_t test_k = 0;
    for (int i : sp.test) {
      const DatasetClip& c = known[static_cast<std::size_t>(i)];
      const int truth = sidx[c.row->style];
      const discriminator::Recognition r = discriminator::recognize(model, c.clip, settings.threads);
      rep.decisions.push_back(
          decision(sp.name, c, std::find(present.begin(), present.end(), c.row->style) != present.end(), model, r));
      const bool acc[2] = {r.accepted_paper, r.accepted_calibrated};
      const int pred[2] = {sidx[model.styles[static_cast<std::size_t>(r.best)]],
                           sidx[model.styles[static_cast<std::size_t>(r.nearest)]]};
      for (int k = 0; k < 2; ++k) {
        if (!acc[k])
          ++rejected[k];
        else if (pred[k] == truth)
          ++correct[k];
        ++rep.methods[static_cast<std::size_t>(k)].confusion[static_cast<std::size_t>(
            truth)][acc[k] ? static_cast<std::size_t>(pred[k]) : static_cast<std::size_t>(S)];
      }
      correct[3] += pred[1] == truth ? 1 : 0;
      ++rep.methods[3].confusion[static_cast<std::size_t>(truth)][static_cast<std::size_t>(pred[1])];
      const int sv = svm_pred[test_k++];
      correct[4] += sv == truth ? 1 : 0;
      ++rep.methods[4].confusion[static_cast<std::size_t>(truth)][static_cast<std::size_t>(sv)];
      const int nn = nn_dtw_label(model, train_feats, train_style, test_feats[test_k - 1], S);
      if (nn == truth) ++correct[2];
      ++rep.methods[2].confusion[static_cast<std::size_t>(truth)][static_cast<std::size_t>(nn)];
    }
    int unknown_rej[2] = {0, 0};
    for (const DatasetClip& u : unknown) {
      const discriminator::Recognition r = discriminator::recognize(model, u.clip, settings.threads);
      rep.decisions.push_back(decision(sp.name, u, false, model, r));
      unknown_rej[0] += r.accepted_paper ? 0 : 1;
      unknown_rej[1] += r.accepted_calibrated ? 0 : 1;
    }
    const double n = static_cast<double>(sp.test.size());
    for (int k = 0; k < 5; ++k) {
      rep.methods[static_cast<std::size_t>(k)].accuracy.push_back(correct[k] / n);
      rep.methods[static_cast<std::size_t>(k)].false_reject.push_back(rejected[k] / n);
      if (!unknown.empty())
        rep.methods[static_cast<std::size_t>(k)].unknown_reject.push_back(
            k < 2 ? unknown_rej[k] / static_cast<double>(unknown.size()) : 0.0);
    }
    if (log) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "%s: closed-set %.3f, paper %.3f (reject %.2f), calibrated %.3f (reject %.2f, unknown rejected "
                    "%.2f), 1-NN-DTW %.3f, RBF-SVM %.3f",
                    sp.name.c_str(), correct[3] / n, correct[0] / n, rejected[0] / n, correct[1] / n, rejected[1] / n,
                    unknown.empty() ? 0.0 : unknown_rej[1] / static_cast<double>(unknown.size()), correct[2] / n,
                    correct[4] / n);
      log(buf + std::string("; clips shorter than a window: ") + model.diagnostics.short_clips);
    }
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

std::vector<OpenSetRun> leave_one_style_out(const std::vector<DatasetClip>& known,
                                            const std::vector<std::string>& styles,
                                            const std::vector<std::string>& subjects,
                                            const discriminator::Settings& settings, const Log& log,
                                            std::vector<Decision>* decisions) {
  std::vector<OpenSetRun> out;
  for (std::size_t k = 0; k < styles.size(); ++k) {
    OpenSetRun run;
    run.left_out = styles[k];
    run.held_out_subject = subjects[k % subjects.size()];
    std::vector<std::string> trained;
    for (const std::string& s : styles)
      if (s != run.left_out) trained.push_back(s);
    std::vector<discriminator::TrainingClip> train;
    std::vector<const DatasetClip*> test, unknown;
    for (const DatasetClip& c : known) {
      if (c.row->style == run.left_out)
        unknown.push_back(&c);
      else if (c.row->subject == run.held_out_subject)
        test.push_back(&c);
      else
        train.push_back({c.row->path, c.row->subject, c.row->style, c.clip});
    }
    if (unknown.empty() || test.empty()) continue;
    const discriminator::Model model = discriminator::train(train, trained, settings);
    int rej[2] = {0, 0}, fr[2] = {0, 0};
    const std::string split = "open set, " + run.left_out + " left out";
    std::map<std::string, int> nearest;
    for (const DatasetClip* c : unknown) {
      const discriminator::Recognition r = discriminator::recognize(model, c->clip, settings.threads);
      if (decisions) decisions->push_back(decision(split, *c, false, model, r));
      rej[0] += r.accepted_paper ? 0 : 1;
      rej[1] += r.accepted_calibrated ? 0 : 1;
      ++nearest[model.styles[static_cast<std::size_t>(r.nearest)]];
    }
    run.taken_for.assign(nearest.begin(), nearest.end());
    std::stable_sort(run.taken_for.begin(), run.taken_for.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    for (const DatasetClip* c : test) {
      const discriminator::Recognition r = discriminator::recognize(model, c->clip, settings.threads);
      if (decisions) decisions->push_back(decision(split, *c, true, model, r));
      fr[0] += r.accepted_paper ? 0 : 1;
      fr[1] += r.accepted_calibrated ? 0 : 1;
    }
    run.unknown_clips = static_cast<int>(unknown.size());
    run.unknown_reject_paper = rej[0] / static_cast<double>(unknown.size());
    run.unknown_reject_calibrated = rej[1] / static_cast<double>(unknown.size());
    run.false_reject_paper = fr[0] / static_cast<double>(test.size());
    run.false_reject_calibrated = fr[1] / static_cast<double>(test.size());
    if (log) {
      char buf[256];
      std::snprintf(
          buf, sizeof buf,
          "open set, %s left out (subject %s held out): unknown rejected %.2f, known rejected %.2f (calibrated)",
          run.left_out.c_str(), run.held_out_subject.c_str(), run.unknown_reject_calibrated,
          run.false_reject_calibrated);
      log(buf);
    }
    out.push_back(run);
  }
  return out;
}

namespace {
std::string csv_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
}  // namespace

std::string open_set_csv(const std::vector<OpenSetRun>& runs) {
  std::string out =
      "left_out,held_out_subject,unknown_clips,unknown_rejected_calibrated,unknown_rejected_paper,"
      "known_rejected_calibrated,known_rejected_paper,taken_for\n";
  char buf[160];
  for (const OpenSetRun& o : runs) {
    std::string taken;
    for (const auto& [style, n] : o.taken_for) taken += (taken.empty() ? "" : ";") + style + ":" + std::to_string(n);
    std::snprintf(buf, sizeof buf, ",%d,%.4f,%.4f,%.4f,%.4f,", o.unknown_clips, o.unknown_reject_calibrated,
                  o.unknown_reject_paper, o.false_reject_calibrated, o.false_reject_paper);
    out += csv_quoted(o.left_out) + "," + csv_quoted(o.held_out_subject) + buf + csv_quoted(taken) + "\n";
  }
  return out;
}

std::string report_json(const DiscriminatorReport& r) {
  nlohmann::json j;
  j["dataset"] = r.dataset;
  j["styles"] = r.styles;
  j["splits"] = r.splits;
  for (const MethodScore& m : r.methods) {
    nlohmann::json per_style = nlohmann::json::object();
    for (std::size_t s = 0; s < r.styles.size(); ++s) {
      int total = 0;
      for (int v : m.confusion[s]) total += v;
      per_style[r.styles[s]] = total ? static_cast<double>(m.confusion[s][s]) / total : 0.0;
    }
    j[m.name] = {{"accuracy", {{"mean", mean(m.accuracy)}, {"sd", sd(m.accuracy)}, {"per_split", m.accuracy}}},
                 {"per_style", per_style},
                 {"confusion", m.confusion},
                 {"false_reject", mean(m.false_reject)},
                 {"unknown_reject",
                  m.unknown_reject.empty() ? nlohmann::json(nullptr) : nlohmann::json(mean(m.unknown_reject))}};
  }
  if (!r.open_set.empty()) {
    nlohmann::json runs = nlohmann::json::array();
    std::vector<double> ur, fr;
    for (const OpenSetRun& o : r.open_set) {
      runs.push_back({{"left_out", o.left_out},
                      {"held_out_subject", o.held_out_subject},
                      {"unknown_clips", o.unknown_clips},
                      {"unknown_reject_paper", o.unknown_reject_paper},
                      {"unknown_reject_calibrated", o.unknown_reject_calibrated},
                      {"false_reject_paper", o.false_reject_paper},
                      {"false_reject_calibrated", o.false_reject_calibrated},
                      {"taken_for", o.taken_for}});
      ur.push_back(o.unknown_reject_calibrated);
      fr.push_back(o.false_reject_calibrated);
    }
    j["open_set"] = {{"runs", runs}, {"unknown_reject_calibrated", mean(ur)}, {"false_reject_calibrated", mean(fr)}};
    // The headline open-set figure for HDM05 is the leave-one-style-out one.
    j["discriminator_calibrated"]["unknown_reject"] = mean(ur);
  }
  j["crucial_joints"] = r.crucial_joints;
  j["crucial_rule"] = r.crucial_rule;
  j["seconds"] = r.seconds;
  return j.dump(2);
}

std::string decisions_csv(const std::vector<Decision>& ds) {
  std::string out =
      "split,file,style,known,nearest,distance,agreement,novelty,novelty_limit,accepted,style_distances,style_vote_"
      "shares\n";
  char buf[160];
  for (const Decision& d : ds) {
    std::snprintf(buf, sizeof buf, ",%s,%s,%.6f,%.4f,%.6f,%.6f,%s,", d.known ? "yes" : "no",
                  csv_quoted(d.nearest).c_str(), d.distance, d.agreement, d.novelty, d.novelty_limit,
                  d.accepted ? "yes" : "no");
    out += csv_quoted(d.split) + "," + csv_quoted(d.file) + "," + csv_quoted(d.truth) + buf;
    // "style:value;..." in the model's style order.
    auto listing = [&](const std::vector<double>& v, const char* fmt) {
      std::string l;
      for (std::size_t i = 0; i < v.size() && i < d.styles.size(); ++i) {
        char num[32];
        std::snprintf(num, sizeof num, fmt, v[i]);
        l += (i ? ";" : "") + d.styles[i] + ":" + num;
      }
      return csv_quoted(l);
    };
    out += listing(d.style_distance, "%.6f") + "," + listing(d.style_share, "%.4f") + "\n";
  }
  return out;
}

}  // namespace motiongen::eval
