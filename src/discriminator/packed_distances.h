// Distances of one sample to a model's packed crucial-channel templates.
#pragma once

#include <vector>

#include "discriminator/samples.h"
#include "motiongen/discriminator/packed_templates.h"
#include "motiongen/dtw/dtw.h"

namespace motiongen::discriminator {

// Distances of one sample to every set's crucial-channel templates
// (out[k * sets + set] for crucial[k]) through the packed templates: the
// sample's crucial channels written once as rows repeating them
// (row t, column j: channel crucial[j % H]), which every block reads as its
// strided query; up to dtw::kMaxBlocks blocks of a group per kernel pass.
void packed_sample_distances(const Sample& smp, const PackedTemplates& packed, const std::vector<int>& crucial,
                             const dtw::Band& band, std::vector<float>& rows, dtw::LaneWorkspace& ws,
                             std::vector<float>& out);

}  // namespace motiongen::discriminator
