#include "motiongen/discriminator/packed_templates.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <map>

#include "discriminator/packed_distances.h"
#include "motiongen/discriminator/model.h"

namespace motiongen::discriminator {

std::uint64_t packing_fingerprint(const Model& model) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over 64-bit words
  auto mix = [&h](std::uint64_t v) {
    h ^= v;
    h *= 1099511628211ull;
  };
  auto bits = [](float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return static_cast<std::uint64_t>(u);
  };
  mix(static_cast<std::uint64_t>(model.sets()));
  for (int c : model.crucial_channels) mix(static_cast<std::uint64_t>(c));
  for (int set = 0; set < model.sets(); ++set) {
    mix(static_cast<std::uint64_t>(model.template_style[static_cast<std::size_t>(set)]));
    for (int c : model.crucial_channels) {
      const std::vector<float>& t = model.template_of(set, c);
      mix(t.size());
      if (!t.empty()) {
        mix(bits(t.front()));
        mix(bits(t[t.size() / 2]));
        mix(bits(t.back()));
      }
    }
  }
  return h;
}

PackedTemplates packed_templates(const Model& model) {
  const std::size_t crucial_count = model.crucial_channels.size();
  PackedTemplates out;
  out.sets = model.sets();
  out.channels = static_cast<int>(crucial_count);
  out.fingerprint = packing_fingerprint(model);
  if (crucial_count == 0) return out;
  // Template sets by length (a set's templates share the time axis of its
  // reference window).
  std::map<int, std::vector<int>> by_length;
  for (int set = 0; set < model.sets(); ++set) {
    const int length = static_cast<int>(model.template_of(set, model.crucial_channels[0]).size());
    for (int c : model.crucial_channels)
      if (static_cast<int>(model.template_of(set, c).size()) != length) return {};
    by_length[length].push_back(set);
  }
  constexpr std::size_t lanes = dtw::kBlockLanes;
  const float* seqs[lanes];
  for (const auto& [length, sets] : by_length) {
    PackedTemplates::Group g;
    g.length = length;
    g.sets = sets;
    const std::size_t pairs = sets.size() * crucial_count;
    for (std::size_t first = 0; first < pairs; first += lanes) {
      const std::size_t count = std::min(lanes, pairs - first);
      for (std::size_t l = 0; l < count; ++l) {
        const std::size_t pair = first + l;
        seqs[l] = model.template_of(sets[pair / crucial_count], model.crucial_channels[pair % crucial_count]).data();
      }
      g.blocks.emplace_back();
      g.blocks.back().pack(seqs, static_cast<int>(count), length);
    }
    out.groups.push_back(std::move(g));
  }
  return out;
}

bool packing_is_current(const PackedTemplates& packed, const Model& model) {
  return !packed.empty() && packed.sets == model.sets() &&
         packed.channels == static_cast<int>(model.crucial_channels.size()) &&
         packed.fingerprint == packing_fingerprint(model);
}

void pack_templates(Model& model) { model.packed = packed_templates(model); }

void packed_sample_distances(const Sample& smp, const PackedTemplates& packed, const std::vector<int>& crucial,
                             const dtw::Band& band, std::vector<float>& rows, dtw::LaneWorkspace& ws,
                             std::vector<float>& out) {
  const std::size_t set_count = static_cast<std::size_t>(packed.sets), crucial_count = crucial.size();
  constexpr std::size_t lanes = dtw::kBlockLanes;
  const std::size_t width = crucial_count + lanes - 1;
  const std::size_t len = static_cast<std::size_t>(smp.len);
  rows.resize(len * width);
  for (std::size_t j = 0; j < width; ++j) {
    const float* ch = smp.channel(crucial[j % crucial_count]);
    for (std::size_t t = 0; t < len; ++t) rows[t * width + j] = ch[t];
  }
  out.assign(crucial_count * set_count, std::numeric_limits<float>::infinity());
  const float* a[dtw::kMaxBlocks];
  const dtw::LaneBlock* blocks[dtw::kMaxBlocks];
  float d[dtw::kMaxBlocks * lanes];
  for (const PackedTemplates::Group& g : packed.groups) {
    const std::size_t pairs = g.sets.size() * crucial_count, nb = g.blocks.size();
    const bool shifted = shifts(smp, g.length, band);
    const int n = shifted ? g.length : smp.len;
    const float norm = static_cast<float>(n + g.length);
    for (std::size_t b0 = 0; b0 < nb; b0 += dtw::kMaxBlocks) {
      const std::size_t k = std::min<std::size_t>(dtw::kMaxBlocks, nb - b0);
      for (std::size_t q = 0; q < k; ++q) blocks[q] = &g.blocks[b0 + q];
      auto run = [&](int sh) {
        for (std::size_t q = 0; q < k; ++q)
          a[q] = rows.data() + static_cast<std::size_t>(sh) * width + ((b0 + q) * lanes) % crucial_count;
        dtw::lane_distances(a, static_cast<std::ptrdiff_t>(width), n, blocks, static_cast<int>(k), band, ws, d);
        for (std::size_t q = 0; q < k; ++q)
          for (std::size_t l = 0; l < lanes; ++l) {
            const std::size_t pair = (b0 + q) * lanes + l;
            if (pair >= pairs) break;
            float& o = out[(pair % crucial_count) * set_count + static_cast<std::size_t>(g.sets[pair / crucial_count])];
            o = std::min(o, d[q * lanes + l] / norm);
          }
      };
      if (shifted)
        for_each_shift(smp.len, g.length, shift_step(band), run);
      else
        run(0);
    }
  }
}

}  // namespace motiongen::discriminator
