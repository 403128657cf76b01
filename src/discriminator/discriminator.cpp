#include "discriminator/discriminator.h"

#include <omp.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "mocap/error.h"

namespace motiongen::discriminator {

std::string method_name(TemplateMethod m) { return m == TemplateMethod::paper ? "paper" : "dba"; }
int parse_short_crop(const std::string& text) {
  if (text == "auto") return Settings::kAutoShortCrop;
  std::size_t used = 0;
  int v = -2;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || used != text.size() || v < 0 || v == 1)
    throw Error("--short-crop must be auto, 0 or a frame count of at least 2 (got '" + text + "')");
  return v;
}

std::string rule_name(Rule r) { return r == Rule::paper ? "paper" : "calibrated"; }

void Settings::validate() const {
  if (window < 2) throw Error("window must be at least 2 frames");
  if (stride < 1) throw Error("stride must be at least 1 frame");
  if (band_radius < 0) throw Error("band radius must be >= 0");
  if (!(crucial_threshold > 0 && crucial_threshold <= 1)) throw Error("crucial threshold must be in (0, 1]");
  if (min_crucial_joints < 1) throw Error("min crucial joints must be >= 1");
  if (dba_iterations < 1) throw Error("DBA iterations must be >= 1");
  if (templates_per_style < 1) throw Error("templates per style must be >= 1");
  if (max_clustered_windows < 2) throw Error("max clustered windows must be >= 2");
  if (short_crop < kAutoShortCrop || short_crop == 1)
    throw Error("short crop must be auto, 0 (off) or at least 2 frames");
  if (short_crop > 0 && short_crop >= window) throw Error("short crop must be shorter than the window");
  if (short_crop_stride < 1) throw Error("short crop stride must be at least 1 frame");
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
  bool whole = false;  // a clip shorter than the window: compared at every shift (Settings::short_crop)
  std::vector<float> data;
  const float* channel(int c) const { return data.data() + static_cast<std::size_t>(c) * static_cast<std::size_t>(len); }
};

Sample make_sample(const ClipView& w, int clip_index, int style) {
  Sample smp;
  smp.clip = clip_index;
  smp.style = style;
  smp.start = w.start;
  smp.len = w.frames;
  smp.data.resize(static_cast<std::size_t>(w.frames) * static_cast<std::size_t>(w.channels));
  for (int t = 0; t < w.frames; ++t)
    for (int c = 0; c < w.channels; ++c)
      smp.data[static_cast<std::size_t>(c) * static_cast<std::size_t>(w.frames) + static_cast<std::size_t>(t)] = w.at(t, c);
  return smp;
}

// The samples a clip is recognised by: its windows, or the whole clip when
// it is shorter than a window.
std::vector<Sample> cut_samples(const Clip& features, int clip_index, int style, const Settings& s) {
  std::vector<Sample> out;
  for (const ClipView& w : windows(features, s.window, s.stride)) {
    out.push_back(make_sample(w, clip_index, style));
    out.back().whole = s.short_crop > 0 && features.frames() < s.window;
  }
  return out;
}

// The samples templates are built from: the windows, except that a clip
// shorter than the window gives crops of short_crop frames every
// short_crop_stride frames (the whole clip when it is not longer than that).
std::vector<Sample> template_samples(const Clip& features, int clip_index, int style, const Settings& s) {
  if (s.short_crop <= 0 || features.frames() >= s.window || features.frames() <= s.short_crop)
    return cut_samples(features, clip_index, style, s);
  std::vector<Sample> out;
  for (const ClipView& w : windows(features, s.short_crop, s.short_crop_stride)) out.push_back(make_sample(w, clip_index, style));
  return out;
}

// Shifts of a template of length m along a whole-clip sample of length n
// (n > m): 0, step, 2 step, ... and n - m.
template <class F>
void for_each_shift(int n, int m, int step, F&& f) {
  for (int s = 0; s < n - m; s += step) f(s);
  f(n - m);
}
// (Full-band DTW keeps both ends fixed and warps freely: no shifts.)
bool shifts(const Sample& smp, int template_len, const dtw::Band& band) {
  return smp.whole && !band.full && smp.len > template_len;
}
int shift_step(const dtw::Band& band) { return band.radius + 1; }

std::string joint_of(const std::string& channel) { return channel.substr(0, channel.find('.')); }

struct TemplateSets {
  std::vector<std::vector<float>> templates;  // [set * channels + channel]
  std::vector<int> style;                     // per set
};
// Non-owning view of template sets (a model's or a fold's).
struct SetsView {
  const std::vector<std::vector<float>>& templates;
  const std::vector<int>& style;
  SetsView(const std::vector<std::vector<float>>& t, const std::vector<int>& s) : templates(t), style(s) {}
  SetsView(const TemplateSets& ts) : templates(ts.templates), style(ts.style) {}  // NOLINT: implicit on purpose
};

// Summed per-DOF DTW distance (each normalised by the two lengths) between
// every a[i] and b[j]: a.size() x b.size(), row-major (`symmetric`: b is a,
// only j > i is computed and mirrored; the diagonal is 0). Rows go to the DTW
// batch a block at a time, so memory stays bounded whatever the counts.
std::vector<double> cross_distances(const std::vector<const Sample*>& a, const std::vector<const Sample*>& b, int channels,
                                    const Settings& s, bool symmetric = false) {
  const std::size_t na = a.size(), nb = b.size();
  std::vector<double> out(na * nb, 0.0);
  const std::size_t per_row = nb * static_cast<std::size_t>(channels);
  const std::size_t block = std::max<std::size_t>(1, (std::size_t{1} << 18) / std::max<std::size_t>(1, per_row));
  std::vector<dtw::Pair> pairs;
  std::vector<float> d;
  for (std::size_t i0 = 0; i0 < na; i0 += block) {
    const std::size_t i1 = std::min(na, i0 + block);
    pairs.clear();
    for (std::size_t i = i0; i < i1; ++i)
      for (std::size_t j = symmetric ? i + 1 : 0; j < nb; ++j)
        for (int c = 0; c < channels; ++c) pairs.push_back({a[i]->channel(c), a[i]->len, b[j]->channel(c), b[j]->len});
    d.resize(pairs.size());
    dtw::batch_distances(pairs, s.band(), d.data(), thread_count(s.threads));
    std::size_t k = 0;
    for (std::size_t i = i0; i < i1; ++i)
      for (std::size_t j = symmetric ? i + 1 : 0; j < nb; ++j) {
        double sum = 0;
        const double norm = static_cast<double>(a[i]->len + b[j]->len);
        for (int c = 0; c < channels; ++c) sum += d[k++] / norm;
        out[i * nb + j] = sum;
        if (symmetric) out[j * nb + i] = sum;
      }
  }
  return out;
}


// Template sets from the given samples: per style, its windows clustered
// into up to templates_per_style groups, one template per group and DOF
// (styles with no sample get no set).
TemplateSets build_templates(const std::vector<const Sample*>& samples, int styles, int channels, const Settings& s) {
  std::vector<std::vector<const Sample*>> by_style(static_cast<std::size_t>(styles));
  for (const Sample* smp : samples) by_style[static_cast<std::size_t>(smp->style)].push_back(smp);
  struct Group {
    int style;
    std::vector<const Sample*> members;
    int reference;  // the medoid's position in members (-1: the longest)
  };
  std::vector<Group> groups;
  for (int st = 0; st < styles; ++st) {
    const auto& all = by_style[static_cast<std::size_t>(st)];
    if (all.empty()) continue;
    const int k = std::min<int>(s.templates_per_style, static_cast<int>(all.size()));
    if (k <= 1) {
      groups.push_back({st, all, -1});
      continue;
    }
    const int n = static_cast<int>(all.size());
    std::vector<int> pick;  // positions in `all` that are clustered
    const std::size_t cap = static_cast<std::size_t>(std::max(s.max_clustered_windows, k));
    if (all.size() <= cap) {
      pick.resize(all.size());
      std::iota(pick.begin(), pick.end(), 0);
    } else {
      for (std::size_t q = 0; q < cap; ++q) pick.push_back(static_cast<int>(q * all.size() / cap));
    }
    std::vector<const Sample*> sub;
    for (int p : pick) sub.push_back(all[static_cast<std::size_t>(p)]);
    const Clustering cl = k_medoids(cross_distances(sub, sub, channels, s, true), static_cast<int>(sub.size()), k);
    std::vector<int> cluster(static_cast<std::size_t>(n), -1), medoid_at(cl.medoids.size());
    for (std::size_t q = 0; q < pick.size(); ++q) cluster[static_cast<std::size_t>(pick[q])] = cl.cluster[q];
    for (std::size_t g = 0; g < cl.medoids.size(); ++g) medoid_at[g] = pick[static_cast<std::size_t>(cl.medoids[g])];
    if (pick.size() < all.size()) {
      std::vector<const Sample*> rest, medoids;
      std::vector<int> rest_at;
      for (int i = 0; i < n; ++i)
        if (cluster[static_cast<std::size_t>(i)] < 0) {
          rest.push_back(all[static_cast<std::size_t>(i)]);
          rest_at.push_back(i);
        }
      for (int m : medoid_at) medoids.push_back(all[static_cast<std::size_t>(m)]);
      const std::vector<double> dm = cross_distances(rest, medoids, channels, s);
      for (std::size_t r = 0; r < rest.size(); ++r) {
        std::size_t best = 0;
        for (std::size_t g = 1; g < medoids.size(); ++g)
          if (dm[r * medoids.size() + g] < dm[r * medoids.size() + best]) best = g;
        cluster[static_cast<std::size_t>(rest_at[r])] = static_cast<int>(best);
      }
    }
    for (std::size_t g = 0; g < cl.medoids.size(); ++g) {
      Group grp{st, {}, -1};
      for (int i = 0; i < n; ++i)
        if (cluster[static_cast<std::size_t>(i)] == static_cast<int>(g)) {
          if (i == medoid_at[g]) grp.reference = static_cast<int>(grp.members.size());
          grp.members.push_back(all[static_cast<std::size_t>(i)]);
        }
      if (!grp.members.empty()) groups.push_back(std::move(grp));
    }
  }
  TemplateSets out;
  for (const Group& g : groups) out.style.push_back(g.style);
  out.templates.resize(groups.size() * static_cast<std::size_t>(channels));
  const int tasks = static_cast<int>(groups.size()) * channels;
#pragma omp parallel for schedule(dynamic) num_threads(thread_count(s.threads))
  for (int task = 0; task < tasks; ++task) {
    const Group& g = groups[static_cast<std::size_t>(task / channels)];
    const int c = task % channels;
    std::vector<std::vector<float>> seqs;
    seqs.reserve(g.members.size());
    for (const Sample* smp : g.members) seqs.emplace_back(smp->channel(c), smp->channel(c) + smp->len);
    out.templates[static_cast<std::size_t>(task)] = build_template(seqs, s.method, s.band(), s.dba_iterations, g.reference);
  }
  return out;
}

// Scratch of sample_distances (reused across samples).
struct PairScratch {
  std::vector<dtw::Pair> pairs;
  std::vector<int> owner;  // output cell of each pair
  std::vector<float> d;    // DTW distance of each pair
};

// Per-cell distances (DTW over the sum of the two lengths) of one sample to
// every (set, channel-in-list) template: out[k * sets + set] for channels[k].
// A whole-clip sample longer than a template: the smallest over its shifts.
void sample_distances(const Sample& smp, const SetsView& ts, int channels, const std::vector<int>& which,
                      const dtw::Band& band, int threads, PairScratch& scratch, std::vector<float>& out) {
  const std::size_t T = ts.style.size();
  auto& [pairs, owner, d] = scratch;
  pairs.clear();
  owner.clear();
  for (std::size_t k = 0; k < which.size(); ++k)
    for (std::size_t set = 0; set < T; ++set) {
      const auto& t = ts.templates[set * static_cast<std::size_t>(channels) + static_cast<std::size_t>(which[k])];
      const int m = static_cast<int>(t.size());
      const float* q = smp.channel(which[k]);
      const int o = static_cast<int>(k * T + set);
      if (shifts(smp, m, band)) {
        for_each_shift(smp.len, m, shift_step(band), [&](int sh) {
          pairs.push_back({q + sh, m, t.data(), m});
          owner.push_back(o);
        });
      } else {
        pairs.push_back({q, smp.len, t.data(), m});
        owner.push_back(o);
      }
    }
  d.resize(pairs.size());
  dtw::batch_distances(pairs, band, d.data(), threads);
  out.assign(which.size() * T, std::numeric_limits<float>::infinity());
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    float& o = out[static_cast<std::size_t>(owner[p])];
    o = std::min(o, d[p] / static_cast<float>(pairs[p].n + pairs[p].m));
  }
}

// What a DOF's vote compares: the summed cost along the warping path (Eq. 1),
// i.e. the per-cell distance times the two lengths (the raw sum up to float
// rounding) — for a shifted comparison extrapolated as if it spanned the
// whole sample. (Per-cell distances in votes
// measured worse on HDM05: 88.7 vs 93.8 % accepted.)
float vote_cost(float per_cell, const Sample& smp, const std::vector<float>& tmpl) {
  return per_cell * static_cast<float>(smp.len + static_cast<int>(tmpl.size()));
}

// The template set a DOF votes for: the smallest vote_cost over the sets,
// given the DOF's per-cell distances to every set (dist[set]).
std::size_t voted_set(const float* dist, const Sample& smp, const SetsView& ts, int channels, int channel) {
  auto cost = [&](std::size_t set) {
    return vote_cost(dist[set], smp, ts.templates[set * static_cast<std::size_t>(channels) + static_cast<std::size_t>(channel)]);
  };
  std::size_t best = 0;
  for (std::size_t set = 1; set < ts.style.size(); ++set)
    if (cost(set) < cost(best)) best = set;
  return best;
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
  std::vector<double> style_distance;
};

// Distances of one sample to every set's crucial-channel templates
// (out[k * sets + set] for crucial[k]) through the packed templates: the
// sample's crucial channels written once as rows repeating them
// (row t, column j: channel crucial[j % H]), which every block reads as its
// strided query; up to dtw::kMaxBlocks blocks of a group per kernel pass.
void packed_sample_distances(const Sample& smp, const PackedTemplates& packed, const std::vector<int>& crucial,
                             const dtw::Band& band, std::vector<float>& rows, dtw::LaneWorkspace& ws,
                             std::vector<float>& out) {
  const std::size_t T = static_cast<std::size_t>(packed.sets), H = crucial.size();
  constexpr std::size_t L = dtw::kBlockLanes;
  const std::size_t width = H + L - 1;
  const std::size_t len = static_cast<std::size_t>(smp.len);
  rows.resize(len * width);
  for (std::size_t j = 0; j < width; ++j) {
    const float* ch = smp.channel(crucial[j % H]);
    for (std::size_t t = 0; t < len; ++t) rows[t * width + j] = ch[t];
  }
  out.assign(H * T, std::numeric_limits<float>::infinity());
  const float* a[dtw::kMaxBlocks];
  const dtw::LaneBlock* blocks[dtw::kMaxBlocks];
  float d[dtw::kMaxBlocks * L];
  for (const PackedTemplates::Group& g : packed.groups) {
    const std::size_t pairs = g.sets.size() * H, nb = g.blocks.size();
    const bool shifted = shifts(smp, g.length, band);
    const int n = shifted ? g.length : smp.len;
    const float norm = static_cast<float>(n + g.length);
    for (std::size_t b0 = 0; b0 < nb; b0 += dtw::kMaxBlocks) {
      const std::size_t k = std::min<std::size_t>(dtw::kMaxBlocks, nb - b0);
      for (std::size_t q = 0; q < k; ++q) blocks[q] = &g.blocks[b0 + q];
      auto run = [&](int sh) {
        for (std::size_t q = 0; q < k; ++q) a[q] = rows.data() + static_cast<std::size_t>(sh) * width + ((b0 + q) * L) % H;
        dtw::lane_distances(a, static_cast<std::ptrdiff_t>(width), n, blocks, static_cast<int>(k), band, ws, d);
        for (std::size_t q = 0; q < k; ++q)
          for (std::size_t l = 0; l < L; ++l) {
            const std::size_t pair = (b0 + q) * L + l;
            if (pair >= pairs) break;
            float& o = out[(pair % H) * T + static_cast<std::size_t>(g.sets[pair / H])];
            o = std::min(o, d[q * L + l] / norm);
          }
      };
      if (shifted)
        for_each_shift(smp.len, g.length, shift_step(band), run);
      else
        run(0);
    }
  }
}

// `packed` (optional): Model::packed; distances then come from the packed
// templates (one thread) instead of the pair batch.
ClipScore score_samples(const std::vector<const Sample*>& samples, const SetsView& ts, int styles, int channels,
                        const std::vector<int>& crucial, const dtw::Band& band, int threads,
                        const PackedTemplates* packed = nullptr) {
  ClipScore cs;
  const std::size_t S = static_cast<std::size_t>(styles), T = ts.style.size();
  cs.votes.assign(S, 0);
  std::vector<double> dist_sum(S, 0.0), set_dist(T), style_dist(S);
  PairScratch scratch;
  std::vector<float> d;
  std::vector<float> rows;
  dtw::LaneWorkspace ws;
  for (const Sample* smp : samples) {
    if (packed)
      packed_sample_distances(*smp, *packed, crucial, band, rows, ws, d);
    else
      sample_distances(*smp, ts, channels, crucial, band, threads, scratch, d);
    WindowVotes wv;
    wv.start = smp->start;
    wv.votes.assign(S, 0);
    std::fill(set_dist.begin(), set_dist.end(), 0.0);
    for (std::size_t k = 0; k < crucial.size(); ++k) {
      const std::size_t best = voted_set(d.data() + k * T, *smp, ts, channels, crucial[k]);
      ++wv.votes[static_cast<std::size_t>(ts.style[best])];
      for (std::size_t set = 0; set < T; ++set) set_dist[set] += d[k * T + set];
    }
    // A style's distance in this window: its nearest template set.
    std::fill(style_dist.begin(), style_dist.end(), std::numeric_limits<double>::infinity());
    for (std::size_t set = 0; set < T; ++set) {
      double& sd = style_dist[static_cast<std::size_t>(ts.style[set])];
      sd = std::min(sd, set_dist[set]);
    }
    for (std::size_t st = 0; st < S; ++st) dist_sum[st] += style_dist[st];
    wv.style = static_cast<int>(std::max_element(wv.votes.begin(), wv.votes.end()) - wv.votes.begin());
    for (std::size_t st = 0; st < S; ++st) cs.votes[st] += wv.votes[st];
    cs.windows.push_back(std::move(wv));
  }
  cs.best = static_cast<int>(std::max_element(cs.votes.begin(), cs.votes.end()) - cs.votes.begin());
  const double denom = static_cast<double>(crucial.size()) * static_cast<double>(samples.size());
  cs.agreement = denom > 0 ? cs.votes[static_cast<std::size_t>(cs.best)] / denom : 0;
  cs.distance = denom > 0 ? dist_sum[static_cast<std::size_t>(cs.best)] / denom : 0;
  cs.nearest = static_cast<int>(std::min_element(dist_sum.begin(), dist_sum.end()) - dist_sum.begin());
  cs.nearest_distance = denom > 0 ? dist_sum[static_cast<std::size_t>(cs.nearest)] / denom : 0;
  cs.nearest_agreement = denom > 0 ? cs.votes[static_cast<std::size_t>(cs.nearest)] / denom : 0;
  cs.style_distance = dist_sum;
  for (double& x : cs.style_distance) x = denom > 0 ? x / denom : 0;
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

int Model::first_set(int style) const {
  const auto it = std::find(template_style.begin(), template_style.end(), style);
  return it == template_style.end() ? -1 : static_cast<int>(it - template_style.begin());
}

Clustering k_medoids(const std::vector<double>& dist, int n, int k, int max_iterations) {
  if (n < 1 || k < 1) throw Error("k-medoids needs at least one item and one cluster");
  if (dist.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(n)) throw Error("k-medoids: distance matrix size");
  k = std::min(k, n);
  auto D = [&](int i, int j) { return dist[static_cast<std::size_t>(i) * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)]; };
  // BUILD (PAM): the overall medoid, then greedily the item that lowers the
  // total distance to the nearest medoid most.
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<int> medoids;
  std::vector<char> is_medoid(static_cast<std::size_t>(n), 0);
  for (int m = 0; m < k; ++m) {
    int pick = -1;
    double best_gain = -1;
    for (int c = 0; c < n; ++c) {
      if (is_medoid[static_cast<std::size_t>(c)]) continue;
      double gain = 0;
      for (int i = 0; i < n; ++i) {
        const double cur = nearest[static_cast<std::size_t>(i)];
        const double dc = D(i, c);
        gain += std::isinf(cur) ? -dc : std::max(0.0, cur - dc);
      }
      if (pick < 0 || gain > best_gain) {
        pick = c;
        best_gain = gain;
      }
    }
    medoids.push_back(pick);
    is_medoid[static_cast<std::size_t>(pick)] = 1;
    for (int i = 0; i < n; ++i) nearest[static_cast<std::size_t>(i)] = std::min(nearest[static_cast<std::size_t>(i)], D(i, pick));
  }
  Clustering out;
  out.cluster.assign(static_cast<std::size_t>(n), 0);
  // Every item to its nearest medoid (sorted, so clusters are numbered by
  // their medoid's position); a medoid always keeps its own cluster.
  auto assign = [&] {
    std::sort(medoids.begin(), medoids.end());
    for (int i = 0; i < n; ++i) {
      int best = 0;
      for (int g = 1; g < k; ++g)
        if (D(i, medoids[static_cast<std::size_t>(g)]) < D(i, medoids[static_cast<std::size_t>(best)])) best = g;
      out.cluster[static_cast<std::size_t>(i)] = best;
    }
    for (int g = 0; g < k; ++g) out.cluster[static_cast<std::size_t>(medoids[static_cast<std::size_t>(g)])] = g;
  };
  for (int iter = 0; iter < max_iterations; ++iter) {
    assign();
    bool changed = false;
    for (int g = 0; g < k; ++g) {
      int best = medoids[static_cast<std::size_t>(g)];
      // Start from the current medoid, so a tie keeps it (no drift, no extra rounds).
      double best_sum = 0;
      for (int i = 0; i < n; ++i)
        if (out.cluster[static_cast<std::size_t>(i)] == g) best_sum += D(best, i);
      for (int c = 0; c < n; ++c) {
        if (out.cluster[static_cast<std::size_t>(c)] != g) continue;
        double sum = 0;
        for (int i = 0; i < n; ++i)
          if (out.cluster[static_cast<std::size_t>(i)] == g) sum += D(c, i);
        if (sum < best_sum - 1e-12) {
          best_sum = sum;
          best = c;
        }
      }
      if (best != medoids[static_cast<std::size_t>(g)]) {
        medoids[static_cast<std::size_t>(g)] = best;
        changed = true;
      }
    }
    if (!changed) break;
  }
  assign();  // to the final medoids
  out.medoids = medoids;
  return out;
}

std::vector<float> build_template(const std::vector<std::vector<float>>& seqs, TemplateMethod method,
                                  const dtw::Band& band, int iterations, int reference) {
  if (seqs.empty()) throw Error("no sequences for a template");
  if (reference >= static_cast<int>(seqs.size())) throw Error("template reference out of range");
  std::size_t ref = 0;
  if (reference >= 0) ref = static_cast<std::size_t>(reference);
  else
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

namespace {
// The features a model compares, before normalisation.
Clip feature_clip(const Clip& clip, const Settings& settings) {
  Clip f = features::extract(clip, settings.features);
  if (settings.center) features::center_channels(f);
  if (settings.root_motion) f = concat_channels(f, features::root_motion(clip));
  return f;
}
}  // namespace

Clip model_features(const Model& model, const Clip& clip) {
  const bool other_rate = std::abs(clip.fps() - model.fps) > 1e-6;
  Clip f = feature_clip(other_rate ? resample(clip, model.fps) : clip, model.settings);
  if (f.channel_names() != model.channels) {
    std::vector<std::string> names = model.channels;
    f = select_channels(f, names);  // throws naming a missing channel
  }
  model.normalizer.apply(f);
  return f;
}

namespace {
Model train_one(const std::vector<TrainingClip>& input, const std::vector<std::string>& styles, const Settings& settings,
                const Progress& progress);
}

Model train(const std::vector<TrainingClip>& input, const std::vector<std::string>& styles, const Settings& settings,
            const Progress& progress) {
  settings.validate();
  if (settings.short_crop != Settings::kAutoShortCrop) {
    Model m = train_one(input, styles, settings, progress);
    m.short_clips = settings.short_crop > 0 ? "crops of " + std::to_string(settings.short_crop) + " frames (asked)"
                                            : "whole clips (asked)";
    return m;
  }
  // Auto: only clips shorter than a window care (counted at the model's
  // rate, the first trained clip's, as train_one resamples to it), and only
  // when a crop is shorter than the window.
  bool any_short = false;
  double model_fps = 0;
  for (const TrainingClip& tc : input) {
    if (std::find(styles.begin(), styles.end(), tc.style) == styles.end()) continue;
    if (model_fps <= 0) model_fps = tc.clip.fps();
    const double frames = tc.clip.frames() * (tc.clip.fps() > 0 ? model_fps / tc.clip.fps() : 1.0);
    any_short = any_short || frames < settings.window;
  }
  Settings off = settings;
  off.short_crop = 0;
  if (!any_short || Settings::kAutoShortCropFrames >= settings.window) {
    Model m = train_one(input, styles, off, progress);
    m.short_clips = any_short ? "whole clips (auto: a window of " + std::to_string(settings.window) +
                                    " frames is not longer than the crops of " +
                                    std::to_string(Settings::kAutoShortCropFrames) + ")"
                              : "no training clip is shorter than a window";
    return m;
  }
  Settings on = settings;
  on.short_crop = Settings::kAutoShortCropFrames;
  auto say = [&](const std::string& msg) {
    if (progress) progress(msg);
  };
  const std::string crops = "crops of " + std::to_string(on.short_crop) + " frames";
  say("clips shorter than a window: training with " + crops + " and with whole clips");
  // A candidate that cannot be trained (e.g. no out-of-fold clip named
  // right) leaves the other; both failing reports the whole-clip error.
  Model whole, cropped;
  bool whole_ok = true, cropped_ok = true;
  try {
    cropped = train_one(input, styles, on, progress);
  } catch (const Error& e) {
    cropped_ok = false;
    say(std::string("crops: ") + e.what());
  }
  try {
    whole = train_one(input, styles, off, progress);
  } catch (const Error& e) {
    if (!cropped_ok) throw;
    say(std::string("whole clips: ") + e.what());
    whole_ok = false;
  }
  if (!whole_ok || !cropped_ok) {
    Model& only = whole_ok ? whole : cropped;
    only.short_clips = whole_ok ? "whole clips (auto: crops could not be trained)"
                                : crops + " (auto: whole clips could not be trained)";
    say("kept " + only.short_clips);
    return std::move(only);
  }
  const auto rate = [](const Model& m) {
    char ratio[32];
    std::snprintf(ratio, sizeof ratio, "%.3f", m.oof_ratio);
    return std::to_string(m.oof_correct) + "/" + std::to_string(m.oof_clips) +
           " out-of-fold clips named right, own/other distance " + ratio;
  };
  const bool crop = cropped.oof_correct != whole.oof_correct ? cropped.oof_correct > whole.oof_correct
                                                             : cropped.oof_ratio < whole.oof_ratio;
  Model& kept = crop ? cropped : whole;
  kept.short_clips = crop ? crops + " (auto: " + rate(cropped) + ", whole clips " + rate(whole) + ")"
                          : "whole clips (auto: " + rate(whole) + ", " + crops + " " + rate(cropped) + ")";
  say("kept " + kept.short_clips);
  return std::move(kept);
}

namespace {
Model train_one(const std::vector<TrainingClip>& input, const std::vector<std::string>& styles, const Settings& settings,
                const Progress& progress) {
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
    feats.push_back(feature_clip(c, settings));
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
  // Samples recognised by, and (with crops) the samples templates are built
  // from; without crops the templates come from the samples themselves.
  std::vector<Sample> samples, crops;
  for (std::size_t i = 0; i < feats.size(); ++i) {
    model.normalizer.apply(feats[i]);
    for (auto& s : cut_samples(feats[i], static_cast<int>(i), clip_style[i], settings)) samples.push_back(std::move(s));
    if (settings.short_crop > 0)
      for (auto& s : template_samples(feats[i], static_cast<int>(i), clip_style[i], settings)) crops.push_back(std::move(s));
  }
  const std::vector<Sample>& material = settings.short_crop > 0 ? crops : samples;
  model.training_clips = static_cast<int>(feats.size());
  model.training_windows = static_cast<int>(samples.size());
  const int S = static_cast<int>(styles.size());
  const int C = static_cast<int>(model.channels.size());
  say("templates (" + method_name(settings.method) + "): " + std::to_string(S) + " styles x " + std::to_string(C) +
      " DOF from " + std::to_string(material.size()) + " windows" +
      (material.size() != samples.size() ? " (clips shorter than a window as crops of " + std::to_string(settings.short_crop) + " frames)" : "") +
      " of " + std::to_string(feats.size()) + " clips");
  std::vector<const Sample*> all, all_material;
  for (const Sample& s : samples) all.push_back(&s);
  for (const Sample& s : material) all_material.push_back(&s);
  {
    TemplateSets ts = build_templates(all_material, S, C, settings);
    model.templates = std::move(ts.templates);
    model.template_style = std::move(ts.style);
  }
  const SetsView model_sets(model.templates, model.template_style);

  // Out-of-fold data for Alg. 2 (when asked) and the calibrated rule:
  // templates rebuilt without the held-out clips.
  // Folds hold out whole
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
  std::vector<TemplateSets> fold_sets(static_cast<std::size_t>(folds));
  std::vector<std::vector<const Sample*>> fold_held(static_cast<std::size_t>(folds));
  for (int k = 0; k < folds; ++k) {
    std::vector<const Sample*> train_part;
    for (const Sample& smp : samples)
      if (fold[static_cast<std::size_t>(smp.clip)] == k) fold_held[static_cast<std::size_t>(k)].push_back(&smp);
    for (const Sample& smp : material)
      if (fold[static_cast<std::size_t>(smp.clip)] != k) train_part.push_back(&smp);
    if (!fold_held[static_cast<std::size_t>(k)].empty()) fold_sets[static_cast<std::size_t>(k)] = build_templates(train_part, S, C, settings);
  }

  // Alg. 2: per-DOF nearest-template accuracy on the training windows
  // (Eqs. 4-5), and the same on held-out windows against fold templates.
  say("crucial joints (Alg. 2)");
  std::vector<int> every(static_cast<std::size_t>(C));
  std::iota(every.begin(), every.end(), 0);
  auto count_correct = [&](const std::vector<const Sample*>& which, const SetsView& sets, std::vector<long>& correct) {
    PairScratch scratch;
    std::vector<float> d;
    const std::size_t T = sets.style.size();
    for (const Sample* smp : which) {
      sample_distances(*smp, sets, C, every, settings.band(), thread_count(settings.threads), scratch, d);
      for (int c = 0; c < C; ++c) {
        const std::size_t best = voted_set(d.data() + static_cast<std::size_t>(c) * T, *smp, sets, C, c);
        if (sets.style[best] == smp->style) ++correct[static_cast<std::size_t>(c)];
      }
    }
  };
  std::vector<long> correct(static_cast<std::size_t>(C), 0), correct_oof(static_cast<std::size_t>(C), 0);
  count_correct(all, model_sets, correct);
  long held_windows = 0;
  if (settings.crucial_by == CrucialBy::out_of_fold)
    for (int k = 0; k < folds; ++k) {
      if (fold_held[static_cast<std::size_t>(k)].empty()) continue;
      count_correct(fold_held[static_cast<std::size_t>(k)], fold_sets[static_cast<std::size_t>(k)], correct_oof);
      held_windows += static_cast<long>(fold_held[static_cast<std::size_t>(k)].size());
    }
  model.channel_accuracy.resize(static_cast<std::size_t>(C));
  model.channel_accuracy_oof.assign(held_windows > 0 ? static_cast<std::size_t>(C) : 0, 0.0);
  for (int c = 0; c < C; ++c) {
    model.channel_accuracy[static_cast<std::size_t>(c)] =
        static_cast<double>(correct[static_cast<std::size_t>(c)]) / static_cast<double>(samples.size());
    if (held_windows > 0)
      model.channel_accuracy_oof[static_cast<std::size_t>(c)] =
          static_cast<double>(correct_oof[static_cast<std::size_t>(c)]) / static_cast<double>(held_windows);
  }
  const std::vector<double>& ranking = held_windows > 0 ? model.channel_accuracy_oof : model.channel_accuracy;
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
    joint_acc[j].first = std::min(joint_acc[j].first, ranking[static_cast<std::size_t>(c)]);
    joint_acc[j].second += ranking[static_cast<std::size_t>(c)];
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
  if (settings.crucial_by == CrucialBy::out_of_fold)
    model.crucial_rule += held_windows > 0 ? " (accuracy on held-out windows)"
                                           : " (accuracy on the training windows: no window was held out)";
  model.crucial_joints = crucial;
  for (int c = 0; c < C; ++c)
    if (std::find(crucial.begin(), crucial.end(), joint_of(model.channels[static_cast<std::size_t>(c)])) != crucial.end())
      model.crucial_channels.push_back(c);
  say(model.crucial_rule);

  // Novelty score of a clip: the mean per-cell distance to its nearest
  // style's templates divided by the share of crucial-DOF votes that style
  // gets (far and contested = unknown). One limit, the (1 - target) quantile
  // of the out-of-fold scores of correctly named clips, with a margin.
  std::vector<double> scores;
  int ratio_clips = 0;
  for (int k = 0; k < folds; ++k) {
    std::map<int, std::vector<const Sample*>> held;
    for (const Sample* smp : fold_held[static_cast<std::size_t>(k)]) held[smp->clip].push_back(smp);
    for (const auto& [clip, smps] : held) {
      const ClipScore cs = score_samples(smps, fold_sets[static_cast<std::size_t>(k)], S, C, model.crucial_channels,
                                         settings.band(), thread_count(settings.threads));
      ++model.oof_clips;
      {  // (a style with no template set in this fold has an infinite distance: such clips are not counted)
        const std::size_t own = static_cast<std::size_t>(clip_style[static_cast<std::size_t>(clip)]);
        double other = std::numeric_limits<double>::infinity();
        for (std::size_t st = 0; st < cs.style_distance.size(); ++st)
          if (st != own) other = std::min(other, cs.style_distance[st]);
        const double ratio = cs.style_distance[own] / std::max(other, 1e-12);
        if (std::isfinite(other) && std::isfinite(ratio)) {
          model.oof_ratio += ratio;
          ++ratio_clips;
        }
      }
      if (cs.nearest != clip_style[static_cast<std::size_t>(clip)]) continue;
      ++model.oof_correct;
      scores.push_back(novelty(cs.nearest_distance, cs.nearest_agreement));
    }
  }
  if (ratio_clips > 0) model.oof_ratio /= ratio_clips;
  if (scores.empty()) throw Error("calibration: no out-of-fold clip was named correctly; more training clips are needed");
  // One limit: the (1 - target) quantile of the out-of-fold novelty scores
  // of correctly named clips, with a 10 % margin (out-of-fold data is small
  // and its top quantile sits on the edge).
  constexpr double kMargin = 0.10;
  // (Out-of-fold scores of 0, e.g. identical clips, still give a usable limit.)
  model.novelty_limit = std::max(1e-12, (1 + kMargin) * quantile(scores, 1 - settings.target_false_reject));
  say("calibrated: novelty (distance / vote share) <= " + std::to_string(model.novelty_limit) + " (" +
      std::to_string(scores.size()) + " out-of-fold clips)");
  pack_templates(model);
  return model;
}
}  // namespace

std::uint64_t packing_fingerprint(const Model& model) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over 64-bit words
  auto mix = [&h](std::uint64_t v) {
    h ^= v;
    h *= 1099511628211ull;
  };
  auto bits = [](float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return static_cast<std::uint64_t>(u);
  };
  mix(static_cast<std::uint64_t>(model.sets()));
  for (int c : model.crucial_channels) mix(static_cast<std::uint64_t>(c));
  for (int set = 0; set < model.sets(); ++set) {
    mix(static_cast<std::uint64_t>(model.template_style[static_cast<std::size_t>(set)]));
    for (int c : model.crucial_channels) {
      const std::vector<float>& t = model.template_of(set, c);
      mix(t.size());
      if (!t.empty()) {
        mix(bits(t.front()));
        mix(bits(t[t.size() / 2]));
        mix(bits(t.back()));
      }
    }
  }
  return h;
}

PackedTemplates packed_templates(const Model& model) {
  const std::size_t H = model.crucial_channels.size();
  PackedTemplates out;
  out.sets = model.sets();
  out.channels = static_cast<int>(H);
  out.fingerprint = packing_fingerprint(model);
  if (H == 0) return out;
  // Template sets by length (a set's templates share the time axis of its
  // reference window).
  std::map<int, std::vector<int>> by_length;
  for (int set = 0; set < model.sets(); ++set) {
    const int length = static_cast<int>(model.template_of(set, model.crucial_channels[0]).size());
    for (int c : model.crucial_channels)
      if (static_cast<int>(model.template_of(set, c).size()) != length) return {};
    by_length[length].push_back(set);
  }
  constexpr std::size_t L = dtw::kBlockLanes;
  const float* seqs[L];
  for (const auto& [length, sets] : by_length) {
    PackedTemplates::Group g;
    g.length = length;
    g.sets = sets;
    const std::size_t pairs = sets.size() * H;
    for (std::size_t first = 0; first < pairs; first += L) {
      const std::size_t count = std::min(L, pairs - first);
      for (std::size_t l = 0; l < count; ++l) {
        const std::size_t pair = first + l;
        seqs[l] = model.template_of(sets[pair / H], model.crucial_channels[pair % H]).data();
      }
      g.blocks.emplace_back();
      g.blocks.back().pack(seqs, static_cast<int>(count), length);
    }
    out.groups.push_back(std::move(g));
  }
  return out;
}

void pack_templates(Model& model) { model.packed = packed_templates(model); }

double novelty(double distance, double agreement) { return distance / std::max(agreement, kMinAgreement); }

double calibrated_vote_threshold(const Model& model, const Recognition& r) {
  const double cells = static_cast<double>(model.crucial_channels.size()) * r.windows;
  if (model.legacy_rule) return model.agreement_threshold * cells;
  // Accepted iff distance / max(share, kMinAgreement) <= limit: any vote
  // count does when distance / limit <= kMinAgreement.
  const double share = r.nearest_distance / model.novelty_limit;
  return share <= kMinAgreement ? 0.0 : share * cells;
}

Recognition recognize(const Model& model, const Clip& clip, int threads) {
  const Clip f = model_features(model, clip);
  const std::vector<Sample> samples = cut_samples(f, 0, -1, model.settings);
  if (samples.empty()) throw Error("the clip has no frames to recognise");
  std::vector<const Sample*> ptrs;
  for (const Sample& s : samples) ptrs.push_back(&s);
  const int S = static_cast<int>(model.styles.size());
  const SetsView ts(model.templates, model.template_style);
  // One thread: the packed templates (packed here when the model's are out of
  // date); more threads: the pair batch over them.
  PackedTemplates local;
  const PackedTemplates* packed = nullptr;
  if (thread_count(threads) == 1) {
    const bool fresh = !model.packed.empty() && model.packed.sets == model.sets() &&
                       model.packed.channels == static_cast<int>(model.crucial_channels.size()) &&
                       model.packed.fingerprint == packing_fingerprint(model);
    if (!fresh) local = packed_templates(model);
    if (fresh || !local.empty()) packed = fresh ? &model.packed : &local;
  }
  const ClipScore cs = score_samples(ptrs, ts, S, static_cast<int>(model.channels.size()), model.crucial_channels,
                                     model.settings.band(), threads, packed);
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
  r.style_distance = cs.style_distance;
  r.novelty = novelty(r.nearest_distance, r.nearest_agreement);
  if (!model.legacy_rule) {
    r.accepted_calibrated = r.nearest >= 0 && r.novelty <= model.novelty_limit;
  } else {  // a version-1 model file: its two limits
    r.accepted_calibrated = r.nearest >= 0 && r.nearest_agreement >= model.agreement_threshold - 1e-12 &&
                            r.nearest_distance <= model.distance_limit[static_cast<std::size_t>(r.nearest)];
  }
  return r;
}

}  // namespace motiongen::discriminator
