// `motiongen render`: a filmstrip PNG or an animated GIF of clips, headless.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"
#include "motiongen/render/render.h"

namespace motiongen::cli {
namespace {

struct RenderArgs {
  std::vector<std::string> clips;
  std::string out, frames, view = "front", asf;
  int cell = 240;
  double input_fps = 0;
  bool fixed = false;
};

// "A:B:STEP", "A:B" or "A:" (1-based, inclusive; empty parts take the defaults).
void parse_frames(const std::string& text, render::RenderSettings& s) {
  if (text.empty()) return;
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t colon; (colon = text.find(':', start)) != std::string::npos; start = colon + 1)
    parts.push_back(text.substr(start, colon - start));
  parts.push_back(text.substr(start));
  const auto number = [&](const std::string& p, int fallback) {
    if (p.empty()) return fallback;
    char* end = nullptr;
    const long v = std::strtol(p.c_str(), &end, 10);
    if (*end != '\0' || v < 1 || v > 1000000000)
      throw Error("--frames takes A:B:STEP (frame numbers from 1), not '" + text + "'");
    return static_cast<int>(v);
  };
  if (parts.size() > 3) throw Error("--frames takes A:B:STEP, not '" + text + "'");
  s.first = number(parts[0], 1) - 1;
  if (parts.size() > 1) s.last = number(parts[1], 0) - 1;
  if (parts.size() > 2) s.step = number(parts[2], 0);
}

int run_render(const RenderArgs& a) {
  const std::string ext = extension_of(a.out);
  if (ext != "png" && ext != "gif") throw Error("output must end in .png or .gif, not '." + ext + "'", a.out);
  render::RenderSettings s;
  parse_frames(a.frames, s);
  s.cell = a.cell;
  s.view = render::view_from_name(a.view);
  s.follow_root = !a.fixed;
  s.validate();
  LoadOptions opt;
  if (!a.asf.empty()) opt.asf = a.asf;
  if (a.input_fps > 0) opt.fps = a.input_fps;
  std::vector<Clip> clips;
  for (const std::string& f : a.clips) clips.push_back(load_motion(f, opt));
  std::vector<render::LabeledClip> labeled;
  for (std::size_t i = 0; i < clips.size(); ++i)
    labeled.push_back({std::filesystem::path(a.clips[i]).filename().string(), &clips[i], a.clips[i]});
  const std::string bytes = ext == "png" ? render::render_png(labeled, s) : render::render_gif(labeled, s);
  write_file_atomic(a.out, bytes);
  const std::vector<int> drawn = render::frames_drawn(s, clips.front().frames(), clips.front().fps(), ext == "gif");
  std::printf("wrote %s (%zu clip%s, %zu frame%s each)\n", a.out.c_str(), clips.size(), clips.size() == 1 ? "" : "s",
              drawn.size(), drawn.size() == 1 ? "" : "s");
  return 0;
}

}  // namespace

void add_render(CLI::App& app, Registry& registry) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "Draw clips as skeletons: a filmstrip PNG or an animated GIF, headless");
  sub->add_option("CLIP", args->clips, "clips (.amc or .bvh), drawn side by side")->required();
  sub->add_option("-o,--output", args->out, "OUT.png (a filmstrip) or OUT.gif (animated)")->required();
  sub->add_option("--frames", args->frames,
                  "A:B:STEP frame numbers from 1 (default: 8 frames evenly spread for a PNG, 30 per second for a GIF)");
  sub->add_option("--view", args->view, "front | side | top")
      ->check(CLI::IsMember({"front", "side", "top"}))
      ->capture_default_str();
  sub->add_option("--cell", args->cell, "pixels of one drawing (square)")->capture_default_str();
  sub->add_flag("--fixed", args->fixed, "one fixed view box (default: each drawing follows the root)");
  sub->add_option("--asf", args->asf, "skeleton of AMC inputs (default: found beside each or via MANIFEST.tsv)");
  sub->add_option("--input-fps", args->input_fps,
                  "frame rate of AMC inputs (default: the '# fps' comment, else " + number_text(kDefaultAmcFps) + ")")
      ->check(CLI::PositiveNumber);
  registry.commands.emplace_back(sub, [args] { return run_render(*args); });
}

}  // namespace motiongen::cli
