#include "discriminator/calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "discriminator/scoring.h"
#include "discriminator/threads.h"
#include "motiongen/mocap/error.h"

namespace motiongen::discriminator {

std::string Folds::description() const {
  return by_subject ? "folds by subject (" + std::to_string(count) + ")"
                    : "folds by clip (" + std::to_string(count) + ")";
}

Folds assign_folds(const std::vector<int>& clip_style, const std::vector<std::string>& clip_subject, int asked) {
  std::map<int, std::set<std::string>> style_subjects;
  for (std::size_t i = 0; i < clip_subject.size(); ++i) style_subjects[clip_style[i]].insert(clip_subject[i]);
  Folds out;
  out.by_subject = true;
  for (const auto& [style, subjects] : style_subjects) out.by_subject = out.by_subject && subjects.size() >= 2;
  out.of_clip.resize(clip_style.size());
  out.count = asked;
  if (out.by_subject) {
    std::map<std::string, int> subject_fold;
    for (const std::string& subject : clip_subject) subject_fold.emplace(subject, 0);
    int k = 0;
    for (auto& [subject, fold] : subject_fold) fold = k++;
    out.count = k;
    for (std::size_t i = 0; i < clip_subject.size(); ++i) out.of_clip[i] = subject_fold[clip_subject[i]];
  } else {
    std::vector<int> order(clip_style.size());
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 rng(12345);
    std::shuffle(order.begin(), order.end(), rng);
    for (std::size_t k = 0; k < order.size(); ++k)
      out.of_clip[static_cast<std::size_t>(order[k])] = static_cast<int>(k % static_cast<std::size_t>(asked));
  }
  return out;
}

FoldTemplates build_fold_templates(const Folds& folds, const TrainingSamples& samples, int styles, int channels,
                                   const Settings& settings) {
  FoldTemplates out;
  out.sets.resize(static_cast<std::size_t>(folds.count));
  out.held.resize(static_cast<std::size_t>(folds.count));
  for (int k = 0; k < folds.count; ++k) {
    const std::size_t fold = static_cast<std::size_t>(k);
    std::vector<const Sample*> train_part;
    for (const Sample& smp : samples.windows)
      if (folds.of_clip[static_cast<std::size_t>(smp.clip)] == k) out.held[fold].push_back(&smp);
    for (const Sample& smp : samples.material())
      if (folds.of_clip[static_cast<std::size_t>(smp.clip)] != k) train_part.push_back(&smp);
    if (!out.held[fold].empty()) out.sets[fold] = build_templates(train_part, styles, channels, settings);
  }
  return out;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const std::size_t j = std::min(v.size() - 1, i + 1);
  return v[i] + (pos - static_cast<double>(i)) * (v[j] - v[i]);
}

std::size_t calibrate_novelty(const FoldTemplates& folds, const std::vector<int>& clip_style, Model& model) {
  // Novelty score of a clip: the mean per-cell distance to its nearest
  // style's templates divided by the share of crucial-DOF votes that style
  // gets (far and contested = unknown).
  const Settings& settings = model.settings;
  const int styles = static_cast<int>(model.styles.size());
  const int channels = static_cast<int>(model.channels.size());
  TrainingDiagnostics& diagnostics = model.diagnostics;
  std::vector<double> scores;
  int ratio_clips = 0;
  for (std::size_t k = 0; k < folds.held.size(); ++k) {
    std::map<int, std::vector<const Sample*>> held;
    for (const Sample* smp : folds.held[k]) held[smp->clip].push_back(smp);
    for (const auto& [clip, smps] : held) {
      const ClipScore cs = score_samples(smps, folds.sets[k], styles, channels, model.crucial_channels, settings.band(),
                                         thread_count(settings.threads));
      ++diagnostics.oof_clips;
      {  // (a style with no template set in this fold has an infinite distance: such clips are not counted)
        const std::size_t own = static_cast<std::size_t>(clip_style[static_cast<std::size_t>(clip)]);
        double other = std::numeric_limits<double>::infinity();
        for (std::size_t st = 0; st < cs.style_distance.size(); ++st)
          if (st != own) other = std::min(other, cs.style_distance[st]);
        const double ratio = cs.style_distance[own] / std::max(other, 1e-12);
        if (std::isfinite(other) && std::isfinite(ratio)) {
          diagnostics.oof_ratio += ratio;
          ++ratio_clips;
        }
      }
      if (cs.nearest != clip_style[static_cast<std::size_t>(clip)]) continue;
      ++diagnostics.oof_correct;
      scores.push_back(novelty(cs.nearest_distance, cs.nearest_agreement));
    }
  }
  if (ratio_clips > 0) diagnostics.oof_ratio /= ratio_clips;
  if (scores.empty())
    throw Error("calibration: no out-of-fold clip was named correctly; more training clips are needed");
  // One limit: the (1 - target) quantile of the out-of-fold novelty scores
  // of correctly named clips, with a 10 % margin (out-of-fold data is small
  // and its top quantile sits on the edge).
  constexpr double kMargin = 0.10;
  // (Out-of-fold scores of 0, e.g. identical clips, still give a usable limit.)
  model.novelty_limit = std::max(1e-12, (1 + kMargin) * quantile(scores, 1 - settings.target_false_reject));
  return scores.size();
}

}  // namespace motiongen::discriminator
