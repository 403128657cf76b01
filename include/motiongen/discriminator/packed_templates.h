// A model's crucial-channel templates interleaved for the DTW lane kernel
// (runtime only: never saved, rebuilt from the templates).
#pragma once

#include <cstdint>
#include <vector>

#include "motiongen/dtw/dtw.h"

namespace motiongen::discriminator {

struct Model;

// A model's crucial-channel templates laid out for dtw::lane_distances:
// template sets grouped by template length, and within a group the
// (set, crucial channel) pairs in order set-major, channel-fastest, filling
// the lanes of consecutive blocks (a lane is idle only at a group's end).
// Block b of a group starts at pair b * kBlockLanes, i.e. at crucial channel
// (b * kBlockLanes) % channels: a window's crucial channels repeated along a
// row serve every block as a strided query.
struct PackedTemplates {
  struct Group {
    int length = 0;         // frames of every template in the group
    std::vector<int> sets;  // template sets, in pair order
    std::vector<dtw::LaneBlock> blocks;
  };
  int sets = 0;      // the model's set count when packed
  int channels = 0;  // crucial channels when packed
  // packing_fingerprint() of the model when packed: recognize() repacks when
  // the model's crucial channels or templates changed since.
  std::uint64_t fingerprint = 0;
  std::vector<Group> groups;
  bool empty() const { return groups.empty(); }
};

// Model::packed for the model's templates and crucial channels (empty when
// a set's crucial templates differ in length, which train() never makes).
PackedTemplates packed_templates(const Model& model);
// A hash of what the packing depends on — the crucial channels, each set's
// style, and every crucial template's length, first, middle and last value —
// cheap enough to check on every recognition (not a hash of every value).
std::uint64_t packing_fingerprint(const Model& model);
// Whether `packed` is the packing of the model as it is now.
bool packing_is_current(const PackedTemplates& packed, const Model& model);
void pack_templates(Model& model);

}  // namespace motiongen::discriminator
