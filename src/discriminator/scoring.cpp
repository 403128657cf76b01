#include "discriminator/scoring.h"

#include <algorithm>
#include <limits>

#include "discriminator/packed_distances.h"

namespace motiongen::discriminator {

void sample_distances(const Sample& smp, const SetsView& ts, int channels, const std::vector<int>& which,
                      const dtw::Band& band, int threads, PairScratch& scratch, std::vector<float>& out) {
  const std::size_t set_count = ts.style.size();
  auto& pairs = scratch.pairs;  // references, not a structured binding: the lambda below captures them
  auto& owner = scratch.owner;
  auto& d = scratch.d;
  pairs.clear();
  owner.clear();
  for (std::size_t k = 0; k < which.size(); ++k)
    for (std::size_t set = 0; set < set_count; ++set) {
      const auto& t = ts.templates[set * static_cast<std::size_t>(channels) + static_cast<std::size_t>(which[k])];
      const int m = static_cast<int>(t.size());
      const float* q = smp.channel(which[k]);
      const int o = static_cast<int>(k * set_count + set);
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
  out.assign(which.size() * set_count, std::numeric_limits<float>::infinity());
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    float& o = out[static_cast<std::size_t>(owner[p])];
    o = std::min(o, d[p] / static_cast<float>(pairs[p].n + pairs[p].m));
  }
}

namespace {

// What a DOF's vote compares: the summed cost along the warping path (Eq. 1),
// i.e. the per-cell distance times the two lengths (the raw sum up to float
// rounding) — for a shifted comparison extrapolated as if it spanned the
// whole sample.
float vote_cost(float per_cell, const Sample& smp, const std::vector<float>& tmpl) {
  return per_cell * static_cast<float>(smp.len + static_cast<int>(tmpl.size()));
}

}  // namespace

std::size_t voted_set(const float* dist, const Sample& smp, const SetsView& ts, int channels, int channel) {
  auto cost = [&](std::size_t set) {
    return vote_cost(dist[set], smp,
                     ts.templates[set * static_cast<std::size_t>(channels) + static_cast<std::size_t>(channel)]);
  };
  std::size_t best = 0;
  for (std::size_t set = 1; set < ts.style.size(); ++set)
    if (cost(set) < cost(best)) best = set;
  return best;
}

ClipScore score_samples(const std::vector<const Sample*>& samples, const SetsView& ts, int styles, int channels,
                        const std::vector<int>& crucial, const dtw::Band& band, int threads,
                        const PackedTemplates* packed) {
  ClipScore cs;
  const std::size_t style_count = static_cast<std::size_t>(styles), set_count = ts.style.size();
  cs.votes.assign(style_count, 0);
  std::vector<double> dist_sum(style_count, 0.0), set_dist(set_count), style_dist(style_count);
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
    wv.votes.assign(style_count, 0);
    std::fill(set_dist.begin(), set_dist.end(), 0.0);
    for (std::size_t k = 0; k < crucial.size(); ++k) {
      const std::size_t best = voted_set(d.data() + k * set_count, *smp, ts, channels, crucial[k]);
      ++wv.votes[static_cast<std::size_t>(ts.style[best])];
      for (std::size_t set = 0; set < set_count; ++set) set_dist[set] += d[k * set_count + set];
    }
    // A style's distance in this window: its nearest template set.
    std::fill(style_dist.begin(), style_dist.end(), std::numeric_limits<double>::infinity());
    for (std::size_t set = 0; set < set_count; ++set) {
      double& sd = style_dist[static_cast<std::size_t>(ts.style[set])];
      sd = std::min(sd, set_dist[set]);
    }
    for (std::size_t st = 0; st < style_count; ++st) dist_sum[st] += style_dist[st];
    wv.style = static_cast<int>(std::max_element(wv.votes.begin(), wv.votes.end()) - wv.votes.begin());
    for (std::size_t st = 0; st < style_count; ++st) cs.votes[st] += wv.votes[st];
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

double novelty(double distance, double agreement) { return distance / std::max(agreement, kMinAgreement); }

double calibrated_vote_threshold(const Model& model, const Recognition& r) {
  const double cells = static_cast<double>(model.crucial_channels.size()) * r.windows;
  if (model.legacy_rule) return model.agreement_threshold * cells;
  // Accepted iff distance / max(share, kMinAgreement) <= limit: any vote
  // count does when distance / limit <= kMinAgreement.
  const double share = r.nearest_distance / model.novelty_limit;
  return share <= kMinAgreement ? 0.0 : share * cells;
}

}  // namespace motiongen::discriminator
