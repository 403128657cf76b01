#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"

namespace motiongen::cli {
namespace {

struct ConvertArgs {
  std::string in, out, asf;
  double fps = 0, input_fps = 0;
};

int run_convert(const ConvertArgs& a) {
  const std::string out_ext = extension_of(a.out);
  if (out_ext != "amc" && out_ext != "bvh")
    throw Error("output must end in .amc or .bvh, not '." + out_ext + "'", a.out);
  if (extension_of(a.in) == "asf") throw Error("an ASF holds no motion; convert its AMC", a.in);
  LoadOptions opt;
  if (!a.asf.empty()) opt.asf = a.asf;
  if (a.input_fps > 0) opt.fps = a.input_fps;
  if (stderr_is_terminal()) std::fprintf(stderr, "reading %s ...\n", a.in.c_str());
  Clip clip = load_motion(a.in, opt);
  if (a.fps > 0) clip = resample(clip, a.fps);
  std::vector<std::pair<std::string, std::string>> files;
  if (out_ext == "bvh") {
    const Clip bvh = clip.skeleton()->convention() == Convention::bvh ? clip : acclaim_to_bvh(clip);
    files.emplace_back(a.out, write_bvh(bvh));
  } else {
    const bool from_bvh = clip.skeleton()->convention() == Convention::bvh;
    const Clip amc = from_bvh ? bvh_to_acclaim(clip) : clip;
    files.emplace_back(a.out, write_amc(amc));
    if (from_bvh) files.emplace_back(replace_extension(a.out, "asf"), write_asf(*amc.skeleton()));
  }
  write_files_atomic(files);
  for (const auto& f : files) {
    if (extension_of(f.first) == "asf")
      std::printf("wrote %s (skeleton)\n", f.first.c_str());
    else
      std::printf("wrote %s (%d frames at %g fps)\n", f.first.c_str(), clip.frames(), clip.fps());
  }
  return 0;
}

}  // namespace

void add_convert(CLI::App& app, Registry& registry) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* sub = app.add_subcommand("convert", "Convert between AMC and BVH (by extension), optionally resampling");
  sub->add_option("IN", args->in, "input .amc or .bvh")->required();
  sub->add_option("OUT", args->out, "output .amc or .bvh (BVH -> AMC also writes OUT.asf)")->required();
  sub->add_option("--asf", args->asf, "skeleton for an AMC input (default: found beside it or via MANIFEST.tsv)");
  sub->add_option("--fps", args->fps, "resample to this frame rate")->check(CLI::PositiveNumber);
  sub->add_option("--input-fps", args->input_fps,
                  "frame rate of an AMC input (default: its '# fps' comment, else " + number_text(kDefaultAmcFps) + ")")
      ->check(CLI::PositiveNumber);
  registry.commands.emplace_back(sub, [args] { return run_convert(*args); });
}

}  // namespace motiongen::cli
