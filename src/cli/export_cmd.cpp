// `motiongen export`: a clip's channels, joint positions or rotations as a
// NumPy .npy array or a CSV table.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/arrays.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"

namespace motiongen::cli {
namespace {

struct ExportArgs {
  std::string in, out, asf, what = "positions", rotation = "quat", space = "local", dtype = "float32";
  double input_fps = 0;
  bool json = false;
};

int run_export(const ExportArgs& a) {
  const std::string ext = extension_of(a.out);
  if (ext != "npy" && ext != "csv") throw Error("output must end in .npy or .csv, not '." + ext + "'", a.out);
  ArraySettings settings;
  settings.what = array_content_from_name(a.what);
  settings.rotation = rotation_form_from_name(a.rotation);
  settings.space = rotation_space_from_name(a.space);
  const bool float64 = a.dtype == "float64";
  LoadOptions opt;
  if (!a.asf.empty()) opt.asf = a.asf;
  if (a.input_fps > 0) opt.fps = a.input_fps;
  const Clip clip = load_motion(a.in, opt);
  ClipArray array;
  try {
    array = clip_array(clip, settings);
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(e.reason(), a.in);
  }
  write_file_atomic(a.out, ext == "npy" ? npy_bytes(array, float64) : csv_text(array, float64));
  if (a.json) {
    nlohmann::json j;
    j["file"] = a.in;
    j["output"] = a.out;
    j["what"] = array_content_name(settings.what);
    if (settings.what == ArrayContent::rotations) {
      j["rotation"] = std::string(rotation_form_name(settings.rotation));
      j["space"] = settings.space == RotationSpace::local ? "local" : "world";
    }
    j["shape"] = array.shape;
    j["dtype"] = a.dtype;
    j["fps"] = clip.fps();
    j["names"] = array.names;
    if (!array.parents.empty()) j["parents"] = array.parents;
    j["columns"] = array.columns;
    std::printf("%s\n", j.dump().c_str());
    return 0;
  }
  std::string shape;
  for (std::size_t d : array.shape) shape += (shape.empty() ? "" : " x ") + std::to_string(d);
  std::printf("wrote %s (%s, %s %s)\n", a.out.c_str(), array_content_name(settings.what).c_str(), shape.c_str(),
              a.dtype.c_str());
  return 0;
}

}  // namespace

void add_export(CLI::App& app, Registry& registry) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* sub = app.add_subcommand("export", "A clip's channels, joint positions or rotations as .npy or .csv");
  sub->add_option("IN", args->in, "input .amc or .bvh")->required();
  sub->add_option("-o,--output", args->out, "output .npy (NumPy) or .csv")->required();
  sub->add_option("--what", args->what, "channels | positions | rotations")
      ->check(CLI::IsMember({"channels", "positions", "rotations"}))
      ->capture_default_str();
  sub->add_option("--rotation", args->rotation, "with --what rotations: quat | matrix | expmap | 6d")
      ->check(CLI::IsMember({"quat", "matrix", "expmap", "6d"}))
      ->capture_default_str();
  sub->add_option("--space", args->space, "with --what rotations: local (relative to the parent) | world")
      ->check(CLI::IsMember({"local", "world"}))
      ->capture_default_str();
  sub->add_option("--dtype", args->dtype, "float32 | float64")
      ->check(CLI::IsMember({"float32", "float64"}))
      ->capture_default_str();
  sub->add_option("--asf", args->asf, "skeleton for an AMC input (default: found beside it or via MANIFEST.tsv)");
  sub->add_option("--input-fps", args->input_fps,
                  "frame rate of an AMC input (default: its '# fps' comment, else " + number_text(kDefaultAmcFps) + ")")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--json", args->json, "print the array's metadata as one JSON object");
  registry.commands.emplace_back(sub, [args] { return run_export(*args); });
}

}  // namespace motiongen::cli
