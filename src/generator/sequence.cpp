// Model banks, style sequences and joint repair (no torch here: only the
// Model API).
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "motiongen/generator/generator.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"

namespace motiongen::generator {

const Model* Bank::find(const std::string& style) const {
  for (const Model& m : models)
    if (m.style() == style) return &m;
  return nullptr;
}

std::string Bank::style_list() const {
  std::string list;
  for (const Model& m : models) list += (list.empty() ? "" : ", ") + m.style();
  return list;
}

Bank load_bank(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error("not a folder of generator models", dir);
  std::vector<std::string> paths;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && !is_temporary_file(e.path().string())) paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  Bank bank;
  for (const std::string& p : paths) {
    Model m;
    try {
      m = Model::load(p);
    } catch (const Error& e) {
      // Not a generator model at all: skip it; a damaged one is an error.
      if (e.reason().find("not a motiongen generator model") != std::string::npos) continue;
      throw;
    }
    for (std::size_t i = 0; i < bank.models.size(); ++i)
      if (bank.models[i].style() == m.style())
        throw Error("two models of style '" + m.style() + "' in the bank: " + bank.files[i] + " and " + p, dir);
    bank.models.push_back(std::move(m));
    bank.files.push_back(p);
  }
  if (bank.models.empty()) throw Error("no generator model in the folder", dir);
  return bank;
}

Clip generate_sequence(const Clip& seed, const std::vector<std::pair<const Model*, int>>& parts, int blend_frames) {
  if (blend_frames < 0) throw Error("blend frames must be >= 0");
  Clip out = seed;
  const double turn = full_turn(seed);
  for (const auto& [model, frames] : parts) {
    Clip gen = model->generate(out, frames);
    // Seam: the first frames ease from the previous motion carried on at its
    // last velocity into the new model's frames (smoothstep weights), so the
    // pose speed does not jump where one style's model takes over.
    const int last = out.frames() - 1, k = std::min(blend_frames, gen.frames());
    if (last >= 1)
      for (int c = 0; c < gen.channels(); ++c) {
        double v = static_cast<double>(out.at(last, c)) - out.at(last - 1, c);
        if (is_rotation_channel(gen.channel_names()[static_cast<std::size_t>(c)])) v = std::remainder(v, turn);
        for (int i = 0; i < k; ++i) {
          const double t = static_cast<double>(i + 1) / (k + 1), w = t * t * (3 - 2 * t);
          const double ext = out.at(last, c) + (i + 1) * v;
          gen.at(i, c) = static_cast<float>((1 - w) * ext + w * gen.at(i, c));
        }
      }
    out = concat_frames(out, gen);
  }
  return out;
}

Clip repair(const Model& model, const Clip& clip, const std::vector<std::string>& bones, int first, int last) {
  check_frame_span(clip, first, last);
  if (first < 1) throw Error("repair needs at least one frame before the gap");
  const std::vector<int> ch = bone_channels(clip, bones);
  const Clip before = frame_range(clip, 0, first);
  const int n = last - first + 1;
  const bool has_after = last + 1 < clip.frames();
  const Clip pred = model.generate(before, n + (has_after ? 1 : 0));
  Clip out = clip;
  for (int c : ch) {
    // Linear correction so the filled curve meets the true value after the gap.
    const double err = has_after ? static_cast<double>(clip.at(last + 1, c)) - pred.at(n, c) : 0.0;
    for (int k = 0; k < n; ++k) out.at(first + k, c) = static_cast<float>(pred.at(k, c) + err * (k + 1) / (n + 1));
  }
  return out;
}

}  // namespace motiongen::generator
