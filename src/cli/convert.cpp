#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "motiongen/gltf/gltf.h"
#include "motiongen/mocap/amc.h"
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
  const bool gltf_out = out_ext == "glb" || out_ext == "gltf";
  if (out_ext != "amc" && out_ext != "bvh" && !gltf_out)
    throw Error("output must end in .amc, .bvh, .glb or .gltf, not '." + out_ext + "'", a.out);
  if (extension_of(a.in) == "asf") throw Error("an ASF holds no motion; convert its AMC", a.in);
  LoadOptions opt;
  if (!a.asf.empty()) opt.asf = a.asf;
  if (a.input_fps > 0) opt.fps = a.input_fps;
  if (stderr_is_terminal()) std::fprintf(stderr, "reading %s ...\n", a.in.c_str());
  Clip clip = load_motion(a.in, opt);
  if (a.fps > 0) clip = resample(clip, a.fps);
  if (gltf_out) {
    gltf::GltfSettings settings;
    settings.binary = out_ext == "glb";
    write_file_atomic(a.out, gltf::write_gltf(clip, settings));
    std::printf("wrote %s (%d frames at %g fps, %d joints)\n", a.out.c_str(), clip.frames(), clip.fps(),
                clip.skeleton()->bone_count());
    return 0;
  }
  SaveOptions save;
  save.asf = false;  // an ASF only where the input had none (a BVH)
  for (const std::string& f : save_motion(clip, a.out, save)) {
    if (extension_of(f) == "asf")
      std::printf("wrote %s (skeleton)\n", f.c_str());
    else
      std::printf("wrote %s (%d frames at %g fps)\n", f.c_str(), clip.frames(), clip.fps());
  }
  return 0;
}

}  // namespace

void add_convert(CLI::App& app, Registry& registry) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* sub =
      app.add_subcommand("convert", "Convert between AMC and BVH, or to glTF (by extension), optionally resampling");
  sub->add_option("IN", args->in, "input .amc or .bvh (or .fbx, .glb, .gltf, .dae)")->required();
  sub->add_option("OUT", args->out, "output .amc, .bvh, .glb or .gltf (BVH -> AMC also writes OUT.asf)")->required();
  sub->add_option("--asf", args->asf, "skeleton for an AMC input (default: found beside it or via MANIFEST.tsv)");
  sub->add_option("--fps", args->fps, "resample to this frame rate")->check(CLI::PositiveNumber);
  sub->add_option("--input-fps", args->input_fps,
                  "frame rate of an AMC input (default: its '# fps' comment, else " + number_text(kDefaultAmcFps) + ")")
      ->check(CLI::PositiveNumber);
  registry.commands.emplace_back(sub, [args] { return run_convert(*args); });
}

}  // namespace motiongen::cli
