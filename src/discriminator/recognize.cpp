// Alg. 3: a clip's windows scored against the model's templates, the
// crucial DOF's votes, and both acceptance rules.
#include <utility>

#include "discriminator/samples.h"
#include "discriminator/scoring.h"
#include "discriminator/threads.h"
#include "motiongen/discriminator/recognizer.h"
#include "motiongen/mocap/error.h"

namespace motiongen::discriminator {

namespace {

// `packed` (optional, one thread): the model's packed templates.
Recognition recognize_with(const Model& model, const PackedTemplates* packed, const Clip& clip, int threads) {
  const Clip f = model_features(model, clip);
  const std::vector<Sample> samples = cut_samples(f, 0, -1, model.settings);
  if (samples.empty()) throw Error("the clip has no frames to recognise");
  const SetsView ts(model.templates, model.template_style);
  const ClipScore cs = score_samples(pointers(samples), ts, static_cast<int>(model.styles.size()),
                                     static_cast<int>(model.channels.size()), model.crucial_channels,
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

}  // namespace

Recognizer::Recognizer(Model model) : model_(std::move(model)) {
  if (!packing_is_current(model_.packed, model_)) pack_templates(model_);
}

Recognition Recognizer::recognize(const Clip& clip, int threads) const {
  const bool packed = thread_count(threads) == 1 && !model_.packed.empty();
  return recognize_with(model_, packed ? &model_.packed : nullptr, clip, threads);
}

Recognition recognize(const Model& model, const Clip& clip, int threads) {
  // One thread: the packed templates (packed here when the model's are out of
  // date); more threads: the pair batch over them.
  if (thread_count(threads) != 1) return recognize_with(model, nullptr, clip, threads);
  if (packing_is_current(model.packed, model)) return recognize_with(model, &model.packed, clip, threads);
  const PackedTemplates local = packed_templates(model);
  return recognize_with(model, local.empty() ? nullptr : &local, clip, threads);
}

}  // namespace motiongen::discriminator
