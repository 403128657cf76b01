// `motiongen generate` and `motiongen repair` (torch module).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/torch_commands.h"
#include "motiongen/eval/repair_baselines.h"
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"
#include "motiongen/pipeline/pipeline.h"

namespace motiongen::cli {
namespace {

// The bank's models for --styles STYLE:N,...; `what` gets "walk 100 -> run 50".
std::vector<std::pair<const generator::Model*, int>> bank_parts(const generator::Bank& bank, const GenerateArgs& a,
                                                                std::string& what) {
  std::vector<std::pair<const generator::Model*, int>> parts;
  for (const std::string& item : split_list(a.styles)) {
    const std::size_t colon = item.rfind(':');
    const int n = colon == std::string::npos ? 0 : std::atoi(item.c_str() + colon + 1);
    if (colon == std::string::npos || n <= 0) throw Error("--styles takes STYLE:N items, not '" + item + "'");
    const std::string style = item.substr(0, colon);
    const generator::Model* model = bank.find(style);
    if (!model) {
      throw Error("no model of style '" + style + "' in the bank (it has: " + bank.style_list() + ")", a.bank);
    }
    parts.emplace_back(model, n);
    what += (what.empty() ? "" : " -> ") + style + " " + std::to_string(n);
  }
  return parts;
}

enum class RepairMethod { model, linear, cubic };
const std::map<std::string, RepairMethod>& repair_methods() {
  static const std::map<std::string, RepairMethod> names = {
      {"model", RepairMethod::model}, {"linear", RepairMethod::linear}, {"cubic", RepairMethod::cubic}};
  return names;
}

}  // namespace

int run_generate(const GenerateArgs& a) {
  check_motion_output(a.out);
  if (a.model.empty() == a.bank.empty()) throw Error("give either MODEL or --bank DIR with --styles");
  std::unique_ptr<generator::Model> single;
  std::unique_ptr<generator::Bank> bank;
  std::vector<std::pair<const generator::Model*, int>> parts;
  std::string what;
  if (!a.model.empty()) {
    if (a.frames <= 0) throw Error("--frames N is required with MODEL");
    single = std::make_unique<generator::Model>(generator::Model::load(a.model));
    parts = {{single.get(), a.frames}};
    what = single->style();
  } else {
    if (a.styles.empty()) throw Error("--bank needs --styles STYLE:N,...");
    bank = std::make_unique<generator::Bank>(generator::load_bank(a.bank));
    parts = bank_parts(*bank, a, what);
  }
  retarget::RigClip seed =
      pipeline::load_user_clip(a.seed, a.asf, a.input.input_fps, rig_options(a.input), parts.front().first->skeleton());
  for (const std::string& note : seed.notes)
    std::fprintf(stderr, "motiongen: note: %s: %s\n", a.seed.c_str(), note.c_str());
  if (a.seed_frames > 0) {
    if (a.seed_frames > seed.model.frames())
      throw Error("--seed-frames " + std::to_string(a.seed_frames) + " exceeds the clip's " +
                      std::to_string(seed.model.frames()) + " frames",
                  a.seed);
    seed.model = frame_range(seed.model, 0, a.seed_frames);
    seed.rig = frame_range(seed.rig, 0, a.seed_frames);
  }
  const pipeline::Continuation out = pipeline::continue_clip(seed, parts);
  const bool in_rig = seed.retargeter && extension_of(a.out) == "bvh";
  std::vector<std::string> written;
  if (in_rig) {
    write_file_atomic(a.out, write_bvh(out.rig));
    written.push_back(a.out);
  } else {
    written = write_motion(out.model, a.out, !a.asf.empty() && !seed.retargeter);
  }
  const Clip& result = in_rig ? out.rig : out.model;
  if (a.json) {
    nlohmann::json j;
    j["file"] = a.seed;
    j["output"] = a.out;
    j["styles"] = what;
    j["rig"] = seed.retargeter ? nlohmann::json(seed.map_name()) : nlohmann::json(nullptr);
    j["unmapped_bones"] = seed.unmapped_bones();
    j["frames_read"] = seed.frames_read;
    j["frames_dropped"] = seed.frames_dropped;
    j["seed_frames"] = seed.model.frames();
    j["frames_generated"] = out.frames_generated;
    j["frames_written"] = result.frames();
    j["fps"] = result.fps();
    std::printf("%s\n", j.dump().c_str());
    return 0;
  }
  std::printf("wrote %s (%d seed frames + %d generated, %s, %g fps%s)\n", a.out.c_str(), seed.model.frames(),
              out.frames_generated, what.c_str(), result.fps(), in_rig ? ", in the seed's rig" : "");
  if (written.size() > 1) std::printf("wrote %s (skeleton)\n", written[1].c_str());
  return 0;
}

int run_repair(const RepairArgs& a) {
  check_motion_output(a.out);
  const generator::Model model = generator::Model::load(a.model);
  // The frames of the file as given: no leading rest frame is dropped (--frames counts the file's frames).
  retarget::RigOptions rig = rig_options(a.input);
  rig.drop_rest_frame = false;
  const retarget::RigClip in = pipeline::load_user_clip(a.in, a.asf, a.input.input_fps, rig, model.skeleton());
  for (const std::string& note : in.notes)
    std::fprintf(stderr, "motiongen: note: %s: %s\n", a.in.c_str(), note.c_str());
  const Clip& clip = in.model;
  const std::size_t dash = a.frames.find('-');
  const int first = std::atoi(a.frames.c_str()),
            last = dash == std::string::npos ? 0 : std::atoi(a.frames.c_str() + dash + 1);
  if (dash == std::string::npos || first < 1 || last < first)
    throw Error("--frames takes A-B (AMC frame numbers, 1-based, inclusive), not '" + a.frames + "'");
  // Names of the rig's joints stand for the model bones they carry.
  std::vector<std::string> bones;
  for (const std::string& name : split_list(a.missing)) {
    if (clip.skeleton()->find_bone(name) >= 0) {
      bones.push_back(name);
      continue;
    }
    const std::size_t before = bones.size();
    if (in.retargeter)
      for (const retarget::MapEntry& e : in.retargeter->map().entries)
        if (e.joint == name) bones.push_back(e.bone);
    if (bones.size() == before) throw Error("--missing: no bone or rig joint " + name, a.in);
  }
  if (bones.empty()) throw Error("--missing needs bone names, comma-separated");
  if (a.method == "model" && std::abs(clip.fps() - model.fps()) > 1e-6)
    throw Error("repair with the model needs the clip at the model's " + std::to_string(model.fps()) + " fps", a.in);
  Clip out;
  switch (repair_methods().at(a.method)) {
    case RepairMethod::linear:
      out = eval::repair_linear(clip, bones, first - 1, last - 1);
      break;
    case RepairMethod::cubic:
      out = eval::repair_cubic(clip, bones, first - 1, last - 1);
      break;
    case RepairMethod::model:
      out = generator::repair(model, clip, bones, first - 1, last - 1);
      break;
  }
  if (in.retargeter && extension_of(a.out) == "bvh") {
    // In the rig: the repaired frames carried back, each joint keeping what
    // its frame as read held beyond the model (so joints the repair did not
    // touch come back as they were); every other frame as read.
    Clip out_rig = in.rig;
    for (int f = first - 1; f <= last - 1 && f < out_rig.frames(); ++f) {
      const std::vector<float> hold(in.rig.row(f), in.rig.row(f) + in.rig.channels());
      const std::vector<float> hold_model(in.model.row(f), in.model.row(f) + in.model.channels());
      const Clip back = in.retargeter->to_rig(frame_range(out, f, 1), &hold, &hold_model);
      std::copy(back.row(0), back.row(0) + back.channels(), out_rig.row(f));
    }
    write_file_atomic(a.out, write_bvh(out_rig));
  } else {
    write_motion(out, a.out, !in.retargeter);
  }
  std::printf("wrote %s (%zu bones repaired over frames %d-%d, %s)\n", a.out.c_str(), bones.size(), first, last,
              a.method.c_str());
  return 0;
}

}  // namespace motiongen::cli
