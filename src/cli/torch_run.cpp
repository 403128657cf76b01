// `motiongen run` (torch module): the Fig. 1 pipeline, its result printed and
// the motion written with its record beside it.
#include <cstdio>

#include "cli/discriminator_options.h"
#include "cli/torch_commands.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"
#include "motiongen/pipeline/pipeline.h"

namespace motiongen::cli {

int run_pipeline_command(const RunArgs& a) {
  check_motion_output(a.out);
  pipeline::PipelineSettings s;
  s.clip = a.clip;
  s.asf = a.asf;
  s.input_fps = a.input.input_fps;
  s.rig = rig_options(a.input);
  s.discriminator = a.discriminator;
  s.bank = a.bank;
  s.frames = a.frames;
  s.style = a.style;
  s.rule = enum_from_name(decision_rules(), a.rule);
  s.rule_given = a.rule_given;
  const pipeline::PipelineResult r = pipeline::run_pipeline(s);
  for (const std::string& note : r.read.notes)
    std::fprintf(stderr, "motiongen: note: %s: %s\n", a.clip.c_str(), note.c_str());
  if (r.style_generated.empty()) {
    if (a.json)
      std::printf("%s\n", pipeline::result_json(r, a.out).c_str());
    else
      std::printf("%s: not in the database (nearest %s); nothing generated (use --style S to force one)\n",
                  a.clip.c_str(), r.nearest_style.c_str());
    return 0;
  }
  // The motion, and the record beside it (which `motiongen view` reads for its label).
  // A rig's clip goes out in its own rig as BVH; as AMC, on the model's skeleton.
  if (r.read.retargeter && extension_of(a.out) == "bvh")
    write_file_atomic(a.out, write_bvh(r.rig_output));
  else
    write_motion(r.output, a.out, !a.asf.empty() && !r.read.retargeter);
  write_file_atomic(replace_extension(a.out, "json"), pipeline::result_json(r, a.out, true));
  if (a.json) {
    std::printf("%s\n", pipeline::result_json(r, a.out).c_str());
  } else {
    const std::string verdict = r.accepted ? r.nearest_style : "not in the database (nearest " + r.nearest_style + ")";
    const std::string by = r.method.empty() ? discriminator::rule_name(r.rule) + " rule" : r.method;
    std::printf("%s: %s (%s); generated %s%s; wrote %s (%d input frames + %d generated)\n", a.clip.c_str(),
                verdict.c_str(), by.c_str(), r.style_generated.c_str(), a.style.empty() ? "" : " (--style)",
                a.out.c_str(), r.input.frames(), r.frames_generated());
    if (r.read.retargeter)
      std::printf("  rig %s: read %d frames (%d dropped), written in the rig at %g fps\n", r.read.map_name().c_str(),
                  r.read.frames_read, r.read.frames_dropped, r.read.rig.fps());
  }
  return 0;
}

}  // namespace motiongen::cli
