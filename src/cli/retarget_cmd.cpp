// motiongen retarget: a clip onto another skeleton through the rest poses
// (a BVH rig onto an ASF, or an AMC onto a BVH rig).
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/rig_args.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/convert.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"

namespace motiongen::cli {

namespace {

struct RetargetArgs {
  ClipArgs clip;
  std::string in, to, out, asf, print_map;
  bool json = false;
};

int print_builtin_map(const std::string& name) {
  for (const retarget::RigMap& m : retarget::builtin_maps())
    if (m.name == name) {
      std::cout << retarget::map_text(m);
      return 0;
    }
  std::string names;
  for (const retarget::RigMap& m : retarget::builtin_maps()) names += (names.empty() ? "" : ", ") + m.name;
  throw Error("no built-in map " + name + " (there are: " + names + ")");
}

int run_retarget(const RetargetArgs& a) {
  if (!a.print_map.empty()) return print_builtin_map(a.print_map);
  if (a.in.empty() || a.to.empty() || a.out.empty()) throw Error("retarget needs IN, --to SKELETON and -o OUT");
  const std::string to_ext = extension_of(a.to), out_ext = extension_of(a.out);
  if (to_ext != "asf" && to_ext != "bvh") throw Error("--to must be an .asf skeleton or a .bvh rig", a.to);
  if (out_ext != "amc" && out_ext != "bvh")
    throw Error("output must end in .amc or .bvh, not '." + out_ext + "'", a.out);
  LoadOptions opt;
  if (!a.asf.empty()) opt.asf = a.asf;
  apply_input_fps(a.clip, &opt);
  const Clip clip = load_motion(a.in, opt);
  const retarget::RigOptions rig = rig_options(a.clip);
  nlohmann::json j;
  j["file"] = a.in;
  Clip result;
  std::shared_ptr<const retarget::Retargeter> rt;
  int dropped = 0;
  std::vector<std::string> notes;
  if (to_ext == "asf") {  // a rig onto an ASF
    if (clip.skeleton()->convention() != Convention::bvh)
      throw Error("an AMC onto another ASF: use --to RIG.bvh, or read it with that ASF (--asf)", a.in);
    const retarget::RigClip in = retarget::for_model(clip, a.in, load_asf(a.to), rig);
    result = in.model;
    rt = in.retargeter;
    dropped = in.frames_dropped;
    notes = in.notes;
    if (out_ext == "bvh") result = acclaim_to_bvh(result);
  } else {  // an AMC onto a rig
    if (clip.skeleton()->convention() != Convention::acclaim)
      throw Error("a BVH onto another rig: retarget it onto an ASF first (--to SKELETON.asf), then onto the rig", a.in);
    if (out_ext != "bvh") throw Error("a clip retargeted onto a BVH rig is written as .bvh", a.out);
    const Clip target = load_bvh(a.to);
    try {
      retarget::Settings s;
      s.up_axis = rig.up_axis;
      s.scale = rig.scale;
      if (!rig.rest_file.empty()) {
        const Clip rest = load_bvh(rig.rest_file);
        if (rest.channel_names() != target.channel_names() || rest.frames() < 1)
          throw Error("the rest pose's joints and channels are not the rig's", rig.rest_file);
        s.rest_frame.assign(rest.row(0), rest.row(0) + rest.channels());
      }
      retarget::RigMap map = rig.map_file.empty() ? retarget::detect_map_or_throw(*target.skeleton(), a.to)
                                                  : retarget::load_map(rig.map_file, *target.skeleton());
      rt = std::make_shared<const retarget::Retargeter>(clip.skeleton(), target.skeleton(), std::move(map), s);
    } catch (const Error& e) {
      if (!e.file().empty()) throw;
      throw Error(e.reason(), a.to);
    }
    for (const std::string& n : rt->notes()) notes.push_back(n);
    result = rt->to_rig(clip);
  }
  const std::string text = out_ext == "bvh" ? write_bvh(result) : write_amc(result);
  write_file_atomic(a.out, text);
  for (const std::string& n : notes) std::fprintf(stderr, "motiongen: note: %s\n", n.c_str());
  const char* axes[] = {"x", "y", "z"};
  if (a.json) {
    j["output"] = a.out;
    j["rig"] = rt->map().name;
    j["unmapped_bones"] = rt->unmapped_bones();
    j["ignored_joints"] = rt->ignored_joints();
    j["up"] = axes[rt->up_axis()];
    j["scale"] = rt->scale();
    j["rig_units"] = rt->units_guess();
    j["frames_read"] = clip.frames();
    j["frames_dropped"] = dropped;
    j["frames_written"] = result.frames();
    j["fps"] = result.fps();
    j["notes"] = notes;
    std::cout << j.dump() << "\n";
  } else {
    std::printf("wrote %s (%d frames at %g fps; map %s, rig up %s, scale %g, rig units %s)\n", a.out.c_str(),
                result.frames(), result.fps(), rt->map().name.c_str(), axes[rt->up_axis()], rt->scale(),
                rt->units_guess().c_str());
    if (!rt->unmapped_bones().empty()) {
      std::string list;
      for (const std::string& b : rt->unmapped_bones()) list += " " + b;
      std::printf("  model bones the rig does not carry (at rest):%s\n", list.c_str());
    }
  }
  return 0;
}

}  // namespace

void add_retarget(CLI::App& app, Registry& registry) {
  auto a = std::make_shared<RetargetArgs>();
  CLI::App* sub = app.add_subcommand(
      "retarget",
      "Carry a clip onto another skeleton through the rest poses (a BVH rig onto an ASF, an AMC onto a rig)");
  sub->add_option("IN", a->in, "input .bvh (a rig) or .amc");
  sub->add_option("--to", a->to, "the skeleton to carry it onto: SKELETON.asf or RIG.bvh");
  sub->add_option("-o,--output", a->out, "output .amc or .bvh");
  sub->add_option("--asf", a->asf, "skeleton of an AMC input (default: found beside it or via MANIFEST.tsv)");
  add_clip_options(sub, &a->clip);
  sub->add_option("--print-map", a->print_map, "print a built-in map (cmu-bvh, mixamo, pymo-23, asf) as a map file");
  sub->add_flag("--json", a->json, "one JSON object");
  registry.commands.emplace_back(sub, [a] { return run_retarget(*a); });
}

}  // namespace motiongen::cli
