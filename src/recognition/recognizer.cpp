// The recognizer job: inner cross-validation over the candidates, the winner
// trained on every clip.
#include "motiongen/recognition/recognizer.h"

#include <algorithm>
#include <chrono>

#include "motiongen/mocap/error.h"

namespace motiongen::recognition {

void RecognizerSettings::validate() const {
  if (candidates.empty()) {
    const auto& names = grid_names();
    if (std::find(names.begin(), names.end(), grid) == names.end())
      throw Error("unknown candidate grid '" + grid + "' (full, quick)");
  }
  for (const MethodSpec& c : candidates)
    if (!(c.kind == MethodKind::ensemble && c.members.empty())) c.validate();
  base.validate();
  if (!(target_false_reject > 0 && target_false_reject < 1))
    throw Error("the rejection target must lie between 0 and 1");
  if (trial_folds < 2) throw Error("inner cross-validation needs at least 2 trial folds");
  if (threads < 1) throw Error("threads must be at least 1");
}

RecognizerResult Recognizer::recognize(const Clip& clip) const {
  RecognizerResult r;
  r.scores = method->score(clip);
  r.style = styles()[static_cast<std::size_t>(r.scores.style)];
  r.limit = limits.limit[static_cast<std::size_t>(r.scores.style)];
  r.accepted = limits.accepts(r.scores);
  return r;
}

Recognizer train_recognizer(const std::vector<discriminator::TrainingClip>& clips,
                            const std::vector<std::string>& styles, const RecognizerSettings& settings,
                            const Progress& progress) {
  settings.validate();
  const auto t0 = std::chrono::steady_clock::now();
  if (styles.size() < 2) throw Error("a recognizer needs at least two styles");
  std::vector<discriminator::TrainingClip> own;  // the clips of these styles
  for (const auto& c : clips)
    if (std::find(styles.begin(), styles.end(), c.style) != styles.end()) own.push_back(c);
  const std::vector<MethodSpec> grid =
      settings.candidates.empty() ? named_grid(settings.grid, settings.base) : settings.candidates;
  const InnerFolds folds = inner_folds(own, styles, settings.fold_seed, settings.trial_folds);
  if (progress)
    progress("choosing among " + std::to_string(grid.size()) + " candidates on " + std::to_string(own.size()) +
             " clips, inner folds " + folds.rule);
  const Selection sel =
      select_method(grid, own, styles, folds, settings.target_false_reject, settings.threads, progress);
  Recognizer r;
  r.grid = settings.candidates.empty() ? settings.grid : "custom";
  r.folds_rule = sel.folds_rule;
  r.chosen = sel.chosen;
  r.limits = sel.limits;
  for (const CandidateScore& c : sel.candidates) {
    CandidateRecord rec{c.spec.label(), method_kind_name(c.spec.kind), c.accuracy, c.accepted_right, c.seconds,
                        c.error};
    if (c.oof.empty() && rec.error.empty()) rec.error = "no voter and no other candidate to combine";
    r.candidates.push_back(std::move(rec));
  }
  if (progress) progress("chosen: " + sel.winner().spec.label() + "; training it on every clip");
  r.method = train_method(sel.winner().spec, own, styles, settings.threads);
  for (const std::string& s : styles)
    r.clips_per_style.push_back(
        static_cast<int>(std::count_if(own.begin(), own.end(), [&](const auto& c) { return c.style == s; })));
  for (const auto& c : own)
    if (c.clip.skeleton() && c.clip.skeleton()->convention() == Convention::acclaim) {
      r.skeleton = c.clip.skeleton();
      break;
    }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace motiongen::recognition
