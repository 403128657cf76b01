// Distances of samples to template sets, the crucial DOF's votes, and a
// clip's score over its samples (Alg. 3's counts and the calibrated rule's
// distances).
#pragma once

#include <cstddef>
#include <vector>

#include "discriminator/samples.h"
#include "discriminator/template_sets.h"
#include "motiongen/discriminator/packed_templates.h"
#include "motiongen/discriminator/recognizer.h"
#include "motiongen/dtw/dtw.h"

namespace motiongen::discriminator {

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
                      const dtw::Band& band, int threads, PairScratch& scratch, std::vector<float>& out);

// The template set a DOF votes for: the smallest summed path cost over the
// sets, given the DOF's per-cell distances to every set (dist[set]).
std::size_t voted_set(const float* dist, const Sample& smp, const SetsView& ts, int channels, int channel);

struct ClipScore {
  std::vector<int> votes;
  std::vector<WindowVotes> windows;
  int best = -1;     // most votes (Alg. 3)
  int nearest = -1;  // smallest mean crucial-DOF distance
  double agreement = 0;
  double distance = 0;  // mean per-cell distance to `best`
  double nearest_distance = 0;
  double nearest_agreement = 0;  // share of crucial-DOF votes for `nearest`
  std::vector<double> style_distance;
};

// `packed` (optional): Model::packed; distances then come from the packed
// templates (one thread) instead of the pair batch.
ClipScore score_samples(const std::vector<const Sample*>& samples, const SetsView& ts, int styles, int channels,
                        const std::vector<int>& crucial, const dtw::Band& band, int threads,
                        const PackedTemplates* packed = nullptr);

}  // namespace motiongen::discriminator
