// Job names built from the experiment's parameters.
#include "reproduce/job_names.h"

namespace motiongen::reproduce::job_names {

const char* variant_name(DiscriminatorVariant variant) {
  switch (variant) {
    case DiscriminatorVariant::paper:
      return "paper";
    case DiscriminatorVariant::ours:
      return "default";
    case DiscriminatorVariant::expmap_dba:
      return "expmap-dba";
    case DiscriminatorVariant::expmap_dba_w300:
      return "expmap-dba-w300";
    case DiscriminatorVariant::root_motion:
      return "root-motion";
  }
  return "?";
}

const std::vector<DiscriminatorVariant>& discriminator_variants() {
  static const std::vector<DiscriminatorVariant> variants = {
      DiscriminatorVariant::paper, DiscriminatorVariant::ours, DiscriminatorVariant::expmap_dba,
      DiscriminatorVariant::expmap_dba_w300, DiscriminatorVariant::root_motion};
  return variants;
}

std::string discriminator_eval(eval::Dataset dataset, DiscriminatorVariant variant) {
  return std::string("disc-") + eval::dataset_name(dataset) + "-" + variant_name(variant);
}

std::string discriminator_nested_eval(eval::Dataset dataset) {
  return std::string("disc-") + eval::dataset_name(dataset) + "-nested";
}

namespace {
std::string grid_tag(int layers, int units) { return std::to_string(layers) + "x" + std::to_string(units); }
}  // namespace

std::string grid_model(int layers, int units) { return "grid-" + grid_tag(layers, units); }

std::string table1_eval(int layers, int units, bool held_out) {
  return "table1-" + grid_tag(layers, units) + (held_out ? "-test" : "-train");
}

const char* ablation_name(WalkAblation ablation) {
  switch (ablation) {
    case WalkAblation::no_rollout:
      return "no-rollout";
    case WalkAblation::full_rate:
      return "full-rate";
    case WalkAblation::absolute:
      return "absolute";
    case WalkAblation::no_clipping:
      return "no-clipping";
    case WalkAblation::world_root:
      return "world-root";
  }
  return "?";
}

const std::vector<WalkAblation>& walk_ablations() {
  static const std::vector<WalkAblation> ablations = {WalkAblation::no_rollout, WalkAblation::full_rate,
                                                      WalkAblation::absolute, WalkAblation::no_clipping,
                                                      WalkAblation::world_root};
  return ablations;
}

std::string ablation_model(WalkAblation ablation) { return std::string("ablation-") + ablation_name(ablation); }
std::string ablation_eval(WalkAblation ablation) { return std::string("goal-walk-") + ablation_name(ablation); }

const char* ablation_name(SlowWalkAblation ablation) {
  switch (ablation) {
    case SlowWalkAblation::world_root:
      return "world-root";
    case SlowWalkAblation::no_tempo:
      return "no-tempo";
    case SlowWalkAblation::no_mirror:
      return "no-mirror";
    case SlowWalkAblation::short_window:
      return "short-window";
  }
  return "?";
}

const std::vector<SlowWalkAblation>& slow_walk_ablations() {
  static const std::vector<SlowWalkAblation> ablations = {SlowWalkAblation::world_root, SlowWalkAblation::no_tempo,
                                                          SlowWalkAblation::no_mirror, SlowWalkAblation::short_window};
  return ablations;
}

std::string ablation_model(SlowWalkAblation ablation) {
  return std::string("ablation-slow-") + ablation_name(ablation);
}
std::string ablation_eval(SlowWalkAblation ablation) { return std::string("goal-slow-") + ablation_name(ablation); }

}  // namespace motiongen::reproduce::job_names
