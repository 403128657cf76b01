#include "discriminator/crucial_joints.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>

#include "discriminator/scoring.h"
#include "discriminator/threads.h"

namespace motiongen::discriminator {

std::string joint_of(const std::string& channel) { return channel.substr(0, channel.find('.')); }

CrucialChoice rank_joints(const std::vector<std::string>& channels, const std::vector<double>& ranking,
                          const Settings& settings) {
  // A joint is crucial when all its DOF reach the threshold.
  std::vector<std::string> joints;
  std::map<std::string, std::pair<double, double>> joint_acc;  // worst, mean
  std::map<std::string, int> joint_n;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const std::string j = joint_of(channels[c]);
    if (!joint_acc.count(j)) {
      joints.push_back(j);
      joint_acc[j] = {1.0, 0.0};
    }
    joint_acc[j].first = std::min(joint_acc[j].first, ranking[c]);
    joint_acc[j].second += ranking[c];
    ++joint_n[j];
  }
  CrucialChoice out;
  for (const std::string& j : joints)
    if (joint_acc[j].first >= settings.crucial_threshold - 1e-12) out.joints.push_back(j);
  if (static_cast<int>(out.joints.size()) >= settings.min_crucial_joints) {
    out.rule = std::to_string(out.joints.size()) + " joints have every DOF at or above the threshold " +
               std::to_string(settings.crucial_threshold);
    return out;
  }
  std::vector<std::string> ranked = joints;
  std::stable_sort(ranked.begin(), ranked.end(), [&](const std::string& a, const std::string& b) {
    const double ma = joint_acc[a].second / joint_n[a], mb = joint_acc[b].second / joint_n[b];
    if (ma != mb) return ma > mb;
    return joint_acc[a].first > joint_acc[b].first;
  });
  out.rule = "only " + std::to_string(out.joints.size()) + " joints reach the threshold " +
             std::to_string(settings.crucial_threshold) + "; took the " + std::to_string(settings.min_crucial_joints) +
             " best-ranked joints (by mean DOF accuracy, then worst DOF)";
  out.joints.assign(
      ranked.begin(),
      ranked.begin() + std::min<std::size_t>(ranked.size(), static_cast<std::size_t>(settings.min_crucial_joints)));
  return out;
}

void choose_crucial_joints(const std::vector<const Sample*>& windows, const FoldTemplates& folds, Model& model) {
  const Settings& settings = model.settings;
  const SetsView model_sets(model.templates, model.template_style);
  const int channels = static_cast<int>(model.channels.size());
  const std::size_t channel_count = model.channels.size();
  std::vector<int> every(channel_count);
  std::iota(every.begin(), every.end(), 0);
  auto count_correct = [&](const std::vector<const Sample*>& which, const SetsView& sets, std::vector<long>& correct) {
    PairScratch scratch;
    std::vector<float> d;
    const std::size_t set_count = sets.style.size();
    for (const Sample* smp : which) {
      sample_distances(*smp, sets, channels, every, settings.band(), thread_count(settings.threads), scratch, d);
      for (int c = 0; c < channels; ++c) {
        const std::size_t best = voted_set(d.data() + static_cast<std::size_t>(c) * set_count, *smp, sets, channels, c);
        if (sets.style[best] == smp->style) ++correct[static_cast<std::size_t>(c)];
      }
    }
  };
  std::vector<long> correct(channel_count, 0), correct_oof(channel_count, 0);
  count_correct(windows, model_sets, correct);
  long held_windows = 0;
  if (settings.crucial_by == CrucialBy::out_of_fold)
    for (std::size_t k = 0; k < folds.held.size(); ++k) {
      if (folds.held[k].empty()) continue;
      count_correct(folds.held[k], folds.sets[k], correct_oof);
      held_windows += static_cast<long>(folds.held[k].size());
    }
  TrainingDiagnostics& diagnostics = model.diagnostics;
  diagnostics.channel_accuracy.resize(channel_count);
  diagnostics.channel_accuracy_oof.assign(held_windows > 0 ? channel_count : 0, 0.0);
  for (std::size_t c = 0; c < channel_count; ++c) {
    diagnostics.channel_accuracy[c] = static_cast<double>(correct[c]) / static_cast<double>(windows.size());
    if (held_windows > 0)
      diagnostics.channel_accuracy_oof[c] = static_cast<double>(correct_oof[c]) / static_cast<double>(held_windows);
  }
  const std::vector<double>& ranking =
      held_windows > 0 ? diagnostics.channel_accuracy_oof : diagnostics.channel_accuracy;
  CrucialChoice choice = rank_joints(model.channels, ranking, settings);
  diagnostics.crucial_rule = std::move(choice.rule);
  if (settings.crucial_by == CrucialBy::out_of_fold)
    diagnostics.crucial_rule += held_windows > 0 ? " (accuracy on held-out windows)"
                                                 : " (accuracy on the training windows: no window was held out)";
  model.crucial_joints = std::move(choice.joints);
  for (std::size_t c = 0; c < channel_count; ++c)
    if (std::find(model.crucial_joints.begin(), model.crucial_joints.end(), joint_of(model.channels[c])) !=
        model.crucial_joints.end())
      model.crucial_channels.push_back(static_cast<int>(c));
}

}  // namespace motiongen::discriminator
