#include <algorithm>
#include <cmath>
#include <numeric>

#include "discriminator/template_sets.h"
#include "discriminator/threads.h"
#include "motiongen/discriminator/k_medoids.h"
#include "motiongen/discriminator/templates.h"
#include "motiongen/mocap/error.h"

namespace motiongen::discriminator {

std::vector<float> build_template(const std::vector<std::vector<float>>& seqs, TemplateMethod method,
                                  const dtw::Band& band, int iterations, int reference) {
  if (seqs.empty()) throw Error("no sequences for a template");
  if (reference >= static_cast<int>(seqs.size())) throw Error("template reference out of range");
  std::size_t ref = 0;
  if (reference >= 0)
    ref = static_cast<std::size_t>(reference);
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
      e[static_cast<std::size_t>(t)] =
          static_cast<float>(sum[static_cast<std::size_t>(t)] / count[static_cast<std::size_t>(t)]);
  }
  return e;
}

std::vector<double> cross_distances(const std::vector<const Sample*>& a, const std::vector<const Sample*>& b,
                                    int channels, const Settings& s, bool symmetric) {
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
    out.templates[static_cast<std::size_t>(task)] =
        build_template(seqs, s.method, s.band(), s.dba_iterations, g.reference);
  }
  return out;
}

}  // namespace motiongen::discriminator
