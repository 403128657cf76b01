#include "discriminator/discriminator.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "mocap/error.h"

namespace motiongen::discriminator {

std::string method_name(TemplateMethod m) { return m == TemplateMethod::paper ? "paper" : "dba"; }
std::string rule_name(Rule r) { return r == Rule::paper ? "paper" : "calibrated"; }

void Settings::validate() const {
  if (window < 2) throw Error("window must be at least 2 frames");
  if (stride < 1) throw Error("stride must be at least 1 frame");
  if (band_radius < 0) throw Error("band radius must be >= 0");
  if (!(crucial_threshold > 0 && crucial_threshold <= 1)) throw Error("crucial threshold must be in (0, 1]");
  if (min_crucial_joints < 1) throw Error("min crucial joints must be >= 1");
  if (dba_iterations < 1) throw Error("DBA iterations must be >= 1");
  if (calibration_folds < 2) throw Error("calibration folds must be >= 2");
  if (!(target_false_reject > 0 && target_false_reject < 1)) throw Error("target false-reject rate must be in (0, 1)");
}

namespace {

int thread_count(int threads) { return threads > 0 ? threads : omp_get_max_threads(); }

// One window of one clip, channel-major: data[c * len + t].
struct Sample {
  int clip = 0;
  int style = -1;
  int start = 0;
  int len = 0;
  std::vector<float> data;
  const float* channel(int c) const { return data.data() + static_cast<std::size_t>(c) * static_cast<std::size_t>(len); }
};

std::vector<Sample> cut_samples(const Clip& features, int clip_index, int style, const Settings& s) {
  std::vector<Sample> out;
  for (const ClipView& w : windows(features, s.window, s.stride)) {
    Sample smp;
    smp.clip = clip_index;
    smp.style = style;
    smp.start = w.start;
    smp.len = w.frames;
    smp.data.resize(static_cast<std::size_t>(w.frames) * static_cast<std::size_t>(w.channels));
    for (int t = 0; t < w.frames; ++t)
      for (int c = 0; c < w.channels; ++c)
        smp.data[static_cast<std::size_t>(c) * static_cast<std::size_t>(w.frames) + static_cast<std::size_t>(t)] = w.at(t, c);
    out.push_back(std::move(smp));
  }
  return out;
}

std::string joint_of(const std::string& channel) { return channel.substr(0, channel.find('.')); }

// Templates [style * channels + channel] from the given samples (styles with
// no sample get an empty template).
std::vector<std::vector<float>> build_templates(const std::vector<const Sample*>& samples, int styles, int channels,
                                                const Settings& s) {
  std::vector<std::vector<float>> out(static_cast<std::size_t>(styles) * static_cast<std::size_t>(channels));
  std::vector<std::vector<const Sample*>> by_style(static_cast<std::size_t>(styles));
  for (const Sample* smp : samples) by_style[static_cast<std::size_t>(smp->style)].push_back(smp);
  const int tasks = styles * channels;
#pragma omp parallel for schedule(dynamic) num_threads(thread_count(s.threads))
  for (int task = 0; task < tasks; ++task) {
    const int st = task / channels, c = task % channels;
    const auto& group = by_style[static_cast<std::size_t>(st)];
    if (group.empty()) continue;
    std::vector<std::vector<float>> seqs;
    seqs.reserve(group.size());
    for (const Sample* smp : group) seqs.emplace_back(smp->channel(c), smp->channel(c) + smp->len);
    out[static_cast<std::size_t>(task)] = build_template(seqs, s.method, s.band(), s.dba_iterations);
  }
  return out;
}

// Distances of one sample to every (style, channel-in-list) template:
// out[k * styles + st] for channels[k].
void sample_distances(const Sample& smp, const std::vector<std::vector<float>>& templates, int styles, int channels,
                      const std::vector<int>& which, const dtw::Band& band, int threads, std::vector<dtw::Pair>& pairs,
                      std::vector<float>& out) {
  pairs.clear();
  for (int c : which)
    for (int st = 0; st < styles; ++st) {
      const auto& t = templates[static_cast<std::size_t>(st) * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)];
      pairs.push_back({smp.channel(c), smp.len, t.empty() ? smp.channel(c) : t.data(),
                       t.empty() ? smp.len : static_cast<int>(t.size())});
    }
  out.resize(pairs.size());
  dtw::batch_distances(pairs, band, out.data(), threads);
  // Styles without a template can never be nearest.
  for (std::size_t k = 0; k < which.size(); ++k)
    for (int st = 0; st < styles; ++st)
      if (templates[static_cast<std::size_t>(st) * static_cast<std::size_t>(channels) + static_cast<std::size_t>(which[k])].empty())
        out[k * static_cast<std::size_t>(styles) + static_cast<std::size_t>(st)] = std::numeric_limits<float>::infinity();
}

struct ClipScore {
  std::vector<int> votes;
  std::vector<WindowVotes> windows;
  int best = -1;           // most votes (Alg. 3)
  int nearest = -1;        // smallest mean crucial-DOF distance
  double agreement = 0;
  double distance = 0;     // mean per-cell distance to `best`
  double nearest_distance = 0;
  double nearest_agreement = 0;  // share of crucial-DOF votes for `nearest`
};

ClipScore score_samples(const std::vector<const Sample*>& samples, const std::vector<std::vector<float>>& templates,
                        int styles, int channels, const std::vector<int>& crucial, const dtw::Band& band, int threads) {
  ClipScore cs;
  cs.votes.assign(static_cast<std::size_t>(styles), 0);
  std::vector<double> dist_sum(static_cast<std::size_t>(styles), 0.0);
  std::vector<dtw::Pair> pairs;
  std::vector<float> d;
  for (const Sample* smp : samples) {
    sample_distances(*smp, templates, styles, channels, crucial, band, threads, pairs, d);
    WindowVotes wv;
    wv.start = smp->start;
    wv.votes.assign(static_cast<std::size_t>(styles), 0);
    for (std::size_t k = 0; k < crucial.size(); ++k) {
      int best = 0;
      for (int st = 1; st < styles; ++st)
        if (d[k * static_cast<std::size_t>(styles) + static_cast<std::size_t>(st)] <
            d[k * static_cast<std::size_t>(styles) + static_cast<std::size_t>(best)])
          best = st;
      ++wv.votes[static_cast<std::size_t>(best)];
      for (int st = 0; st < styles; ++st) {
        const std::size_t idx = k * static_cast<std::size_t>(styles) + static_cast<std::size_t>(st);
        const auto& t = templates[static_cast<std::size_t>(st) * static_cast<std::size_t>(channels) + static_cast<std::size_t>(crucial[k])];
        dist_sum[static_cast<std::size_t>(st)] += d[idx] / static_cast<double>(smp->len + static_cast<int>(t.size()));
      }
    }
    wv.style = static_cast<int>(std::max_element(wv.votes.begin(), wv.votes.end()) - wv.votes.begin());
    for (int st = 0; st < styles; ++st) cs.votes[static_cast<std::size_t>(st)] += wv.votes[static_cast<std::size_t>(st)];
    cs.windows.push_back(std::move(wv));
  }
  cs.best = static_cast<int>(std::max_element(cs.votes.begin(), cs.votes.end()) - cs.votes.begin());
  const double denom = static_cast<double>(crucial.size()) * static_cast<double>(samples.size());
  cs.agreement = denom > 0 ? cs.votes[static_cast<std::size_t>(cs.best)] / denom : 0;
  cs.distance = denom > 0 ? dist_sum[static_cast<std::size_t>(cs.best)] / denom : 0;
  cs.nearest = static_cast<int>(std::min_element(dist_sum.begin(), dist_sum.end()) - dist_sum.begin());
  cs.nearest_distance = denom > 0 ? dist_sum[static_cast<std::size_t>(cs.nearest)] / denom : 0;
  cs.nearest_agreement = denom > 0 ? cs.votes[static_cast<std::size_t>(cs.nearest)] / denom : 0;
  return cs;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const std::size_t j = std::min(v.size() - 1, i + 1);
  return v[i] + (pos - static_cast<double>(i)) * (v[j] - v[i]);
}

}  // namespace

std::vector<float> build_template(const std::vector<std::vector<float>>& seqs, TemplateMethod method,
                                  const dtw::Band& band, int iterations) {
  if (seqs.empty()) throw Error("no sequences for a template");
  std::size_t ref = 0;
  for (std::size_t i = 1; i < seqs.size(); ++i)
    if (seqs[i].size() > seqs[ref].size()) ref = i;
  std::vector<float> e = seqs[ref];
  const int n = static_cast<int>(e.size());
  dtw::Workspace ws;
  std::vector<std::pair<int, int>> path;
  std::vector<double> sum(static_cast<std::size_t>(n));
  std::vector<int> count(static_cast<std::size_t>(n));
  if (method == TemplateMethod::paper) {
    // Alg. 1 / Eq. 2: fold each sequence into the running template, e_t =
    // min(e_t, s_q) + |e_t - s_q| / 2 (the mean of the pair), on the
    // template's time axis; several q matched to one t are averaged first.
    for (std::size_t p = 0; p < seqs.size(); ++p) {
      if (p == ref) continue;
      const auto& s = seqs[p];
      dtw::distance_with_path(e.data(), n, 1, s.data(), static_cast<int>(s.size()), 1, band, ws, path);
      std::fill(sum.begin(), sum.end(), 0.0);
      std::fill(count.begin(), count.end(), 0);
      for (const auto& [t, q] : path) {
        sum[static_cast<std::size_t>(t)] += s[static_cast<std::size_t>(q)];
        ++count[static_cast<std::size_t>(t)];
      }
      for (int t = 0; t < n; ++t) {
        const double v = sum[static_cast<std::size_t>(t)] / count[static_cast<std::size_t>(t)];
        const double a = e[static_cast<std::size_t>(t)];
        e[static_cast<std::size_t>(t)] = static_cast<float>(std::min(a, v) + std::abs(a - v) / 2);
      }
    }
    return e;
  }
  // DBA (Petitjean et al. 2011): every frame of the template becomes the mean
  // of all values aligned to it, repeated.
  for (int it = 0; it < iterations; ++it) {
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(count.begin(), count.end(), 0);
    for (const auto& s : seqs) {
      dtw::distance_with_path(e.data(), n, 1, s.data(), static_cast<int>(s.size()), 1, band, ws, path);
      for (const auto& [t, q] : path) {
        sum[static_cast<std::size_t>(t)] += s[static_cast<std::size_t>(q)];
        ++count[static_cast<std::size_t>(t)];
      }
    }
    for (int t = 0; t < n; ++t)
      e[static_cast<std::size_t>(t)] = static_cast<float>(sum[static_cast<std::size_t>(t)] / count[static_cast<std::size_t>(t)]);
  }
  return e;
}

Clip model_features(const Model& model, const Clip& clip) {
  const bool other_rate = std::abs(clip.fps() - model.fps) > 1e-6;
  Clip f = features::extract(other_rate ? resample(clip, model.fps) : clip, model.settings.features);
  if (f.channel_names() != model.channels) {
    std::vector<std::string> names = model.channels;
    f = select_channels(f, names);  // throws naming a missing channel
  }
  model.normalizer.apply(f);
  return f;
}

Model train(const std::vector<TrainingClip>& input, const std::vector<std::string>& styles, const Settings& settings,
            const Progress& progress) {
  settings.validate();
  if (styles.size() < 2) throw Error("a discriminator needs at least two styles");
  auto say = [&](const std::string& m) {
    if (progress) progress(m);
  };
  Model model;
  model.settings = settings;
  model.styles = styles;
  std::map<std::string, int> style_index;
  for (std::size_t i = 0; i < styles.size(); ++i) style_index[styles[i]] = static_cast<int>(i);

  // Features of every clip of a trained style.
  std::vector<Clip> feats;
  std::vector<int> clip_style;
  std::vector<const TrainingClip*> used;
  for (const TrainingClip& tc : input) {
    const auto it = style_index.find(tc.style);
    if (it == style_index.end()) continue;
    if (used.empty()) model.fps = tc.clip.fps();
    Clip c = std::abs(tc.clip.fps() - model.fps) > 1e-6 ? resample(tc.clip, model.fps) : tc.clip;
    feats.push_back(features::extract(c, settings.features));
    clip_style.push_back(it->second);
    used.push_back(&tc);
  }
  for (std::size_t i = 0; i < styles.size(); ++i)
    if (std::find(clip_style.begin(), clip_style.end(), static_cast<int>(i)) == clip_style.end())
      throw Error("no training clip of style '" + styles[i] + "'");
  model.channels = feats[0].channel_names();
  std::vector<const Clip*> ptrs;
  for (const Clip& c : feats) ptrs.push_back(&c);
  model.normalizer.fit(ptrs);
  std::vector<Sample> samples;
  for (std::size_t i = 0; i < feats.size(); ++i) {
    model.normalizer.apply(feats[i]);
    auto cut = cut_samples(feats[i], static_cast<int>(i), clip_style[i], settings);
    for (auto& s : cut) samples.push_back(std::move(s));
  }
  model.training_clips = static_cast<int>(feats.size());
  model.training_windows = static_cast<int>(samples.size());
  const int S = static_cast<int>(styles.size());
  const int C = static_cast<int>(model.channels.size());
  say("templates (" + method_name(settings.method) + "): " + std::to_string(S) + " styles x " + std::to_string(C) +
      " DOF from " + std::to_string(samples.size()) + " windows of " + std::to_string(feats.size()) + " clips");
  std::vector<const Sample*> all;
  for (const Sample& s : samples) all.push_back(&s);
  model.templates = build_templates(all, S, C, settings);

  // Alg. 2: per-DOF nearest-template accuracy on the training windows.
  say("crucial joints (Alg. 2)");
  std::vector<int> every(static_cast<std::size_t>(C));
  std::iota(every.begin(), every.end(), 0);
  std::vector<long> correct(static_cast<std::size_t>(C), 0);
  {
    std::vector<dtw::Pair> pairs;
    std::vector<float> d;
    for (const Sample& smp : samples) {
      sample_distances(smp, model.templates, S, C, every, settings.band(), thread_count(settings.threads), pairs, d);
      for (int c = 0; c < C; ++c) {
        int best = 0;
        for (int st = 1; st < S; ++st)
          if (d[static_cast<std::size_t>(c * S + st)] < d[static_cast<std::size_t>(c * S + best)]) best = st;
        if (best == smp.style) ++correct[static_cast<std::size_t>(c)];
      }
    }
  }
  model.channel_accuracy.resize(static_cast<std::size_t>(C));
  for (int c = 0; c < C; ++c)
    model.channel_accuracy[static_cast<std::size_t>(c)] =
        static_cast<double>(correct[static_cast<std::size_t>(c)]) / static_cast<double>(samples.size());
  // A joint is crucial when all its DOF reach the threshold.
  std::vector<std::string> joints;
  std::map<std::string, std::pair<double, double>> joint_acc;  // worst, mean
  std::map<std::string, int> joint_n;
  for (int c = 0; c < C; ++c) {
    const std::string j = joint_of(model.channels[static_cast<std::size_t>(c)]);
    if (!joint_acc.count(j)) {
      joints.push_back(j);
      joint_acc[j] = {1.0, 0.0};
    }
    joint_acc[j].first = std::min(joint_acc[j].first, model.channel_accuracy[static_cast<std::size_t>(c)]);
    joint_acc[j].second += model.channel_accuracy[static_cast<std::size_t>(c)];
    ++joint_n[j];
  }
  std::vector<std::string> crucial;
  for (const std::string& j : joints)
    if (joint_acc[j].first >= settings.crucial_threshold - 1e-12) crucial.push_back(j);
  if (static_cast<int>(crucial.size()) >= settings.min_crucial_joints) {
    model.crucial_rule = std::to_string(crucial.size()) + " joints have every DOF at or above the threshold " +
                         std::to_string(settings.crucial_threshold);
  } else {
    std::vector<std::string> ranked = joints;
    std::stable_sort(ranked.begin(), ranked.end(), [&](const std::string& a, const std::string& b) {
      const double ma = joint_acc[a].second / joint_n[a], mb = joint_acc[b].second / joint_n[b];
      if (ma != mb) return ma > mb;
      return joint_acc[a].first > joint_acc[b].first;
    });
    model.crucial_rule = "only " + std::to_string(crucial.size()) + " joints reach the threshold " +
                         std::to_string(settings.crucial_threshold) + "; took the " +
                         std::to_string(settings.min_crucial_joints) +
                         " best-ranked joints (by mean DOF accuracy, then worst DOF)";
    crucial.assign(ranked.begin(), ranked.begin() + std::min<std::size_t>(ranked.size(), static_cast<std::size_t>(settings.min_crucial_joints)));
  }
  model.crucial_joints = crucial;
  for (int c = 0; c < C; ++c)
    if (std::find(crucial.begin(), crucial.end(), joint_of(model.channels[static_cast<std::size_t>(c)])) != crucial.end())
      model.crucial_channels.push_back(c);
  say(model.crucial_rule);

  // Calibrated rule: out-of-fold scores, templates rebuilt without the
  // held-out clips (crucial DOF as chosen above). Folds hold out whole
  // subjects when every style has clips of two or more subjects (so the
  // limits see what a new performer looks like), else clips.
  std::map<int, std::set<std::string>> style_subjects;
  for (std::size_t i = 0; i < used.size(); ++i) style_subjects[clip_style[i]].insert(used[i]->subject);
  bool by_subject = true;
  for (const auto& [st, subj] : style_subjects) by_subject = by_subject && subj.size() >= 2;
  std::vector<int> fold(feats.size());
  int folds = settings.calibration_folds;
  if (by_subject) {
    std::map<std::string, int> subject_fold;
    for (std::size_t i = 0; i < used.size(); ++i) subject_fold.emplace(used[i]->subject, 0);
    int k = 0;
    for (auto& [subj, f] : subject_fold) f = k++;
    folds = k;
    for (std::size_t i = 0; i < used.size(); ++i) fold[i] = subject_fold[used[i]->subject];
  } else {
    std::vector<int> order(feats.size());
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 rng(12345);
    std::shuffle(order.begin(), order.end(), rng);
    for (std::size_t k = 0; k < order.size(); ++k)
      fold[static_cast<std::size_t>(order[k])] = static_cast<int>(k % static_cast<std::size_t>(folds));
  }
  model.calibration = by_subject ? "folds by subject (" + std::to_string(folds) + ")"
                                 : "folds by clip (" + std::to_string(folds) + ")";
  say("calibration: " + model.calibration);
  std::vector<double> agreements;
  std::vector<std::vector<double>> distances(static_cast<std::size_t>(S));
  for (int k = 0; k < folds; ++k) {
    std::vector<const Sample*> train_part;
    std::map<int, std::vector<const Sample*>> held;
    for (const Sample& s : samples) {
      if (fold[static_cast<std::size_t>(s.clip)] == k) held[s.clip].push_back(&s);
      else train_part.push_back(&s);
    }
    if (held.empty()) continue;
    const auto tmpl = build_templates(train_part, S, C, settings);
    for (const auto& [clip, smps] : held) {
      const ClipScore cs = score_samples(smps, tmpl, S, C, model.crucial_channels, settings.band(), thread_count(settings.threads));
      if (cs.nearest != clip_style[static_cast<std::size_t>(clip)]) continue;
      agreements.push_back(cs.nearest_agreement);
      distances[static_cast<std::size_t>(cs.nearest)].push_back(cs.nearest_distance);
    }
  }
  // Each test takes half the target false-reject rate.
  const double q = settings.target_false_reject / 2;
  // A 10 % margin on both limits: out-of-fold data is small and its
  // quantiles sit on the edge (all agreements 1.0 would reject any dissent).
  constexpr double kMargin = 0.10;
  model.agreement_threshold = (1 - kMargin) * quantile(agreements, q);
  std::vector<double> pooled, medians(static_cast<std::size_t>(S), 0.0);
  for (int st = 0; st < S; ++st) {
    medians[static_cast<std::size_t>(st)] = quantile(distances[static_cast<std::size_t>(st)], 0.5);
    for (double d : distances[static_cast<std::size_t>(st)])
      if (medians[static_cast<std::size_t>(st)] > 0) pooled.push_back(d / medians[static_cast<std::size_t>(st)]);
  }
  const double scale = pooled.empty() ? 1.5 : quantile(pooled, 1 - q);
  double fallback = 0;
  for (double m : medians) fallback = std::max(fallback, m);
  model.distance_limit.resize(static_cast<std::size_t>(S));
  for (int st = 0; st < S; ++st) {
    const double med = medians[static_cast<std::size_t>(st)] > 0 ? medians[static_cast<std::size_t>(st)] : fallback;
    model.distance_limit[static_cast<std::size_t>(st)] = (1 + kMargin) * med * scale;
  }
  say("calibrated: agreement >= " + std::to_string(model.agreement_threshold) + ", distance <= " +
      std::to_string(scale) + " x the style's out-of-fold median (" + std::to_string(agreements.size()) + " clips)");
  return model;
}

Recognition recognize(const Model& model, const Clip& clip, int threads) {
  const Clip f = model_features(model, clip);
  const std::vector<Sample> samples = cut_samples(f, 0, -1, model.settings);
  std::vector<const Sample*> ptrs;
  for (const Sample& s : samples) ptrs.push_back(&s);
  const int S = static_cast<int>(model.styles.size());
  const ClipScore cs = score_samples(ptrs, model.templates, S, static_cast<int>(model.channels.size()), model.crucial_channels,
                                     model.settings.band(), threads);
  Recognition r;
  r.votes = cs.votes;
  r.best = cs.best;
  r.windows = static_cast<int>(samples.size());
  r.window_votes = cs.windows;
  r.paper_threshold = model.paper_threshold_per_window() * r.windows;
  r.accepted_paper = r.best >= 0 && r.votes[static_cast<std::size_t>(r.best)] >= r.paper_threshold - 1e-9;
  r.agreement = cs.agreement;
  r.distance = cs.distance;
  r.nearest = cs.nearest;
  r.nearest_distance = cs.nearest_distance;
  r.nearest_agreement = cs.nearest_agreement;
  r.accepted_calibrated = r.nearest >= 0 && r.nearest_agreement >= model.agreement_threshold - 1e-12 &&
                          r.nearest_distance <= model.distance_limit[static_cast<std::size_t>(r.nearest)];
  return r;
}

}  // namespace motiongen::discriminator
