// Experiment behind a README statement (not a speed benchmark): can per-DOF
// distance calibration reject an unseen HDM05 class? For each class left out
// of training in turn (actor held out as in `eval discriminator`), the model
// (expmap + DBA, one template, 2.5-s windows, band 5; `rm`: + root motion)
// is trained, and per style and DOF the mean and sd of the distance of a
// new actor's clips to their own style are measured out of fold (each
// training actor held out in turn). Every test clip then gets scores from
// its per-DOF distances to its nearest style (z-scores and ratios to those
// means, over all or the crucial DOF) beside the calibrated rule's novelty
// and the nearest style's distance over the second nearest's (ratio12).
// Writes one CSV row per clip to stdout:
//   ./build/bench/openset_probe ../shared/mocap/MANIFEST.tsv rm > probe.csv
// (about 10 min on 2 cores); stderr ends with the share of unseen clips each
// score rejects at the threshold that rejects 5 % of the known clips (set on
// the test clips themselves: the best each score could do).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "motiongen/discriminator/discriminator.h"
#include "motiongen/dtw/dtw.h"
#include "motiongen/eval/protocols.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/manifest.h"

using namespace motiongen;

// Per-channel mean per-cell distance of a clip to one template set, averaged over windows.
static std::vector<double> per_dof(const discriminator::Model& m, const Clip& raw, int set) {
  const Clip f = discriminator::model_features(m, raw);
  const int C = f.channels(), W = m.settings.window, S = m.settings.stride;
  std::vector<int> starts;
  if (f.frames() <= W)
    starts.push_back(-1);
  else
    for (int s = 0; s + W <= f.frames(); s += S) starts.push_back(s);
  std::vector<double> out(static_cast<std::size_t>(C), 0.0);
  dtw::Workspace ws;
  std::vector<float> a;
  for (int st : starts) {
    const int s0 = st < 0 ? 0 : st, n = st < 0 ? f.frames() : W;
    for (int c = 0; c < C; ++c) {
      a.resize(static_cast<std::size_t>(n));
      for (int t = 0; t < n; ++t) a[static_cast<std::size_t>(t)] = f.at(s0 + t, c);
      const auto& tp = m.template_of(set, c);
      const float dist = dtw::distance(a, tp, m.settings.band(), ws);
      out[static_cast<std::size_t>(c)] += dist / (n + static_cast<double>(tp.size())) / starts.size();
    }
  }
  return out;
}

int main(int argc, char** argv) {
  const std::string manifest = argc > 1 ? argv[1] : "../shared/mocap/MANIFEST.tsv";
  const Manifest man = load_manifest(manifest);
  const std::vector<std::string>& styles = eval::hdm05_styles();
  const std::vector<std::string>& subjects = eval::hdm05_actors();
  DatasetFilter f;
  f.dataset = "HDM05";
  f.styles = styles;
  const auto clips = load_dataset(man, man.root, f);
  discriminator::Settings s;
  s.features = features::Kind::expmap;
  s.method = discriminator::TemplateMethod::dba;
  s.templates_per_style = 1;
  s.window = 300;
  s.stride = 150;
  s.band_radius = 5;
  s.root_motion = argc > 2 && std::string(argv[2]) == "rm";
  s.threads = 2;
  const std::vector<std::string> score_names = {"novelty", "zmax",   "zmean", "zcmean",  "rmean",
                                                "rtop5",   "rcmean", "rmax",  "ratio12", "nov_rmean"};
  std::vector<std::vector<double>> known_scores(score_names.size()), unknown_scores(score_names.size());
  std::printf("run,file,known,nearest,novelty,accepted,zmax,zmean,zcmean,rmean,rtop5,rcmean,rmax,ratio12,nov_rmean\n");
  for (std::size_t k = 0; k < styles.size(); ++k) {
    const std::string left = styles[k], held = subjects[k % subjects.size()];
    std::vector<std::string> trained;
    for (const auto& st : styles)
      if (st != left) trained.push_back(st);
    std::vector<discriminator::TrainingClip> train;
    std::vector<const DatasetClip*> test;
    for (const auto& c : clips) {
      if (c.row->style == left)
        test.push_back(&c);
      else if (c.row->subject == held)
        test.push_back(&c);
      else
        train.push_back({c.row->path, c.row->subject, c.row->style, c.clip});
    }
    const discriminator::Model model = discriminator::train(train, trained, s);
    const int C = static_cast<int>(model.channels.size()), S = static_cast<int>(trained.size());
    // Out-of-fold per-DOF distances of each training actor's clips to their own style.
    std::vector<std::vector<std::vector<double>>> oof(static_cast<std::size_t>(S));
    for (const auto& actor : subjects) {
      if (actor == held) continue;
      std::vector<discriminator::TrainingClip> sub;
      std::vector<const discriminator::TrainingClip*> out;
      for (const auto& t : train) {
        if (t.subject == actor)
          out.push_back(&t);
        else
          sub.push_back(t);
      }
      const discriminator::Model fm = discriminator::train(sub, trained, s);
      for (const auto* t : out) {
        const int st = static_cast<int>(std::find(trained.begin(), trained.end(), t->style) - trained.begin());
        // own style's set (1 template per style: set index == first_set)
        auto v = per_dof(fm, t->clip, fm.first_set(st));
        oof[static_cast<std::size_t>(st)].push_back(v);
      }
      std::fprintf(stderr, "run %s: fold %s done\n", left.c_str(), actor.c_str());
    }
    std::vector<std::vector<double>> mu(static_cast<std::size_t>(S), std::vector<double>(static_cast<std::size_t>(C))),
        sd = mu;
    for (int st = 0; st < S; ++st)
      for (int c = 0; c < C; ++c) {
        double a = 0, b = 0;
        const auto& L = oof[static_cast<std::size_t>(st)];
        for (const auto& v : L) a += v[static_cast<std::size_t>(c)];
        a /= std::max<std::size_t>(1, L.size());
        for (const auto& v : L) b += std::pow(v[static_cast<std::size_t>(c)] - a, 2);
        b = std::sqrt(b / std::max<std::size_t>(1, L.size() - 1));
        mu[static_cast<std::size_t>(st)][static_cast<std::size_t>(c)] = std::max(a, 1e-4);
        sd[static_cast<std::size_t>(st)][static_cast<std::size_t>(c)] = std::max(b, 1e-4);
      }
    for (const DatasetClip* c : test) {
      const discriminator::Recognition r = discriminator::recognize(model, c->clip, 2);
      const int n = r.nearest;
      const auto v = per_dof(model, c->clip, model.first_set(n));
      std::vector<double> z, q, zc, qc;
      for (int ch = 0; ch < C; ++ch) {
        const double m0 = mu[static_cast<std::size_t>(n)][static_cast<std::size_t>(ch)],
                     s0 = sd[static_cast<std::size_t>(n)][static_cast<std::size_t>(ch)];
        z.push_back((v[static_cast<std::size_t>(ch)] - m0) / s0);
        q.push_back(v[static_cast<std::size_t>(ch)] / m0);
        if (std::find(model.crucial_channels.begin(), model.crucial_channels.end(), ch) !=
            model.crucial_channels.end()) {
          zc.push_back(z.back());
          qc.push_back(q.back());
        }
      }
      auto mean = [](const std::vector<double>& x) {
        double a = 0;
        for (double y : x) a += y;
        return a / x.size();
      };
      std::vector<double> qs = q;
      std::sort(qs.rbegin(), qs.rend());
      const double top5 = (qs[0] + qs[1] + qs[2] + qs[3] + qs[4]) / 5;
      // The nearest style's distance over the second nearest's.
      std::vector<double> sd_sorted = r.style_distance;
      std::sort(sd_sorted.begin(), sd_sorted.end());
      const double ratio12 = sd_sorted.size() > 1 && sd_sorted[1] > 0 ? sd_sorted[0] / sd_sorted[1] : 1.0;
      const std::vector<double> scores = {r.novelty, *std::max_element(z.begin(), z.end()),
                                          mean(z),   mean(zc),
                                          mean(q),   top5,
                                          mean(qc),  qs[0],
                                          ratio12,   r.novelty * mean(q)};
      std::printf("\"%s\",%s,%s,\"%s\",%.6f,%d", left.c_str(), c->row->path.c_str(),
                  c->row->style == left ? "no" : "yes", trained[static_cast<std::size_t>(n)].c_str(), r.novelty,
                  r.accepted_calibrated ? 1 : 0);
      for (std::size_t i = 1; i < scores.size(); ++i) std::printf(",%.4f", scores[i]);
      std::printf("\n");
      for (std::size_t i = 0; i < scores.size(); ++i)
        (c->row->style == left ? unknown_scores : known_scores)[i].push_back(scores[i]);
    }
    std::fflush(stdout);
  }
  // The score of the known clip at quantile q (the threshold that rejects 1 - q of them).
  auto quantile = [](std::vector<double> k, double q) {
    std::sort(k.begin(), k.end());
    return k[static_cast<std::size_t>(std::ceil(q * static_cast<double>(k.size()))) - 1];
  };
  for (std::size_t i = 0; i < score_names.size(); ++i) {
    const double t = quantile(known_scores[i], 0.95);
    const std::vector<double>& k = known_scores[i];
    const auto rejected =
        std::count_if(unknown_scores[i].begin(), unknown_scores[i].end(), [&](double u) { return u > t; });
    std::fprintf(stderr, "%-8s rejects %.1f %% of %zu unseen clips at 5 %% of %zu known rejected\n",
                 score_names[i].c_str(),
                 100.0 * static_cast<double>(rejected) / static_cast<double>(unknown_scores[i].size()),
                 unknown_scores[i].size(), k.size());
  }
  // Rejected when the novelty or ratio12 passes its 97.5th percentile.
  const std::size_t ratio =
      static_cast<std::size_t>(std::find(score_names.begin(), score_names.end(), "ratio12") - score_names.begin());
  const double tn = quantile(known_scores[0], 0.975), tr = quantile(known_scores[ratio], 0.975);
  auto share = [&](const std::vector<std::vector<double>>& sc) {
    std::size_t n = 0;
    for (std::size_t j = 0; j < sc[0].size(); ++j) n += sc[0][j] > tn || sc[ratio][j] > tr ? 1 : 0;
    return 100.0 * static_cast<double>(n) / static_cast<double>(sc[0].size());
  };
  std::fprintf(stderr,
               "novelty or ratio12 (each at its 97.5th percentile): %.1f %% of unseen, %.1f %% of known rejected\n",
               share(unknown_scores), share(known_scores));
}
