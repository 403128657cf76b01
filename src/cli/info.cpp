
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/gait.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"
#include "motiongen/retarget/rig_map.h"

namespace motiongen::cli {

namespace {

struct InfoArgs {
  std::string file;
  std::string asf;
  double fps = 0;
  bool json = false;
};

std::string format_name(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext == "amc") return "AMC";
  if (ext == "bvh") return "BVH";
  if (ext == "asf") return "ASF";
  return ext;
}

int run_info(const InfoArgs& a) {
  LoadOptions opt;
  if (!a.asf.empty()) opt.asf = a.asf;
  if (a.fps > 0) opt.fps = a.fps;
  std::string asf_used;
  const Clip clip = load_motion(a.file, opt, &asf_used);
  const Skeleton& sk = *clip.skeleton();
  const int channels = clip.channels();
  std::vector<double> lo(static_cast<std::size_t>(channels), std::numeric_limits<double>::infinity());
  std::vector<double> hi(static_cast<std::size_t>(channels), -std::numeric_limits<double>::infinity());
  for (int f = 0; f < clip.frames(); ++f) {
    const float* row = clip.row(f);
    for (int c = 0; c < channels; ++c) {
      lo[static_cast<std::size_t>(c)] = std::min<double>(lo[static_cast<std::size_t>(c)], row[c]);
      hi[static_cast<std::size_t>(c)] = std::max<double>(hi[static_cast<std::size_t>(c)], row[c]);
    }
  }
  const int rotational = static_cast<int>(rotational_channel_names(sk).size());
  // The built-in skeleton map the joint names fit (null: none; an ASF's own bone names are "asf").
  std::string why;
  const std::optional<retarget::RigMap> rig = retarget::detect_map(sk, &why);
  // An AMC has no rate in the file: say when its motion looks too fast for the one assumed.
  const std::string rate_warning = extension_of(a.file) == "amc" ? frame_rate_warning(clip) : std::string();
  if (!rate_warning.empty()) std::fprintf(stderr, "motiongen: warning: %s: %s\n", a.file.c_str(), rate_warning.c_str());
  if (a.json) {
    nlohmann::json j;
    j["file"] = a.file;
    j["format"] = format_name(a.file);
    if (!asf_used.empty()) j["skeleton_file"] = asf_used;
    j["skeleton"] = sk.name();
    j["frames"] = clip.frames();
    j["fps"] = clip.fps();
    j["duration_s"] = clip.duration_seconds();
    j["channels"] = channels;
    j["rotational_dof"] = rotational;
    j["bones"] = sk.bone_count();
    j["angle_unit"] = clip.angle_unit() == AngleUnit::degrees ? "deg" : "rad";
    j["length_unit"] = sk.units().length;
    j["rig"] = rig ? nlohmann::json(rig->name) : nlohmann::json(nullptr);
    j["frame_rate_warning"] = rate_warning.empty() ? nlohmann::json(nullptr) : nlohmann::json(rate_warning);
    if (rig) {
      nlohmann::json m = nlohmann::json::object();
      for (const retarget::MapEntry& e : rig->entries) m[e.bone] = e.joint;
      j["rig_map"] = m;
    }
    nlohmann::json bones = nlohmann::json::array();
    for (const Bone& b : sk.bones()) {
      nlohmann::json dofs = nlohmann::json::array();
      for (Dof d : b.dofs) dofs.push_back(std::string(dof_name(d)));
      bones.push_back({{"name", b.name},
                       {"parent", b.parent < 0 ? nlohmann::json(nullptr) : nlohmann::json(sk.bone(b.parent).name)},
                       {"length", b.length},
                       {"dof", dofs}});
    }
    j["bone_list"] = bones;
    j["channel_names"] = clip.channel_names();
    nlohmann::json mn = nlohmann::json::array(), mx = nlohmann::json::array();
    for (int c = 0; c < channels; ++c) {
      if (clip.frames() == 0) {
        mn.push_back(nullptr);
        mx.push_back(nullptr);
      } else {
        mn.push_back(lo[static_cast<std::size_t>(c)]);
        mx.push_back(hi[static_cast<std::size_t>(c)]);
      }
    }
    j["min"] = mn;
    j["max"] = mx;
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::printf("file:       %s\n", a.file.c_str());
  std::printf("format:     %s%s%s\n", format_name(a.file).c_str(), asf_used.empty() ? "" : " with skeleton ",
              asf_used.c_str());
  std::printf("skeleton:   %s, %d bones (root included), %d channels (%d rotational DOF)\n",
              sk.name().empty() ? "(unnamed)" : sk.name().c_str(), sk.bone_count(), channels, rotational);
  if (rig)
    std::printf("rig:        %s (%zu model bones mapped)\n", rig->name.c_str(), rig->entries.size());
  else
    std::printf("rig:        no built-in map fits (%s): pass --map FILE to commands that read it\n", why.c_str());
  std::printf("units:      length %g, angles in %s\n", sk.units().length,
              clip.angle_unit() == AngleUnit::degrees ? "degrees" : "radians");
  std::printf("frames:     %d\n", clip.frames());
  std::printf("fps:        %g\n", clip.fps());
  std::printf("duration:   %.3f s\n", clip.duration_seconds());
  if (clip.frames() > 0) {
    std::printf("\n%-16s %12s %12s\n", "channel", "min", "max");
    for (int c = 0; c < channels; ++c)
      std::printf("%-16s %12.4f %12.4f\n", clip.channel_names()[static_cast<std::size_t>(c)].c_str(),
                  lo[static_cast<std::size_t>(c)], hi[static_cast<std::size_t>(c)]);
  }
  return 0;
}

}  // namespace

void add_info(CLI::App& app, Registry& registry) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* sub = app.add_subcommand("info", "Describe a motion file: skeleton, frames, fps, value ranges");
  sub->add_option("FILE", args->file, "an .amc, .bvh or .asf file")->required();
  sub->add_option("--asf", args->asf, "skeleton for an AMC (default: found beside it or via MANIFEST.tsv)");
  sub->add_option("--input-fps", args->fps,
                  "frame rate of an AMC (default: its '# fps' comment, else " + number_text(kDefaultAmcFps) + ")")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--json", args->json, "print one JSON object");
  registry.commands.emplace_back(sub, [args] { return run_info(*args); });
}

}  // namespace motiongen::cli
