// `motiongen generate` and `motiongen repair` (torch module).
#include <cstdio>
#include <cstdlib>
#include <map>

#include "cli/torch_commands.h"
#include "motiongen/eval/repair_baselines.h"
#include "motiongen/generator/generator.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/error.h"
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
  const Clip seed = pipeline::load_amc_clip(a.seed, a.asf, a.seed_frames, "--seed-frames");
  Clip out;
  std::string what;
  if (!a.model.empty()) {
    if (a.frames <= 0) throw Error("--frames N is required with MODEL");
    const generator::Model model = generator::Model::load(a.model);
    out = generator::generate_sequence(seed, {{&model, a.frames}});
    what = model.style();
  } else {
    if (a.styles.empty()) throw Error("--bank needs --styles STYLE:N,...");
    const generator::Bank bank = generator::load_bank(a.bank);
    out = generator::generate_sequence(seed, bank_parts(bank, a, what));
  }
  const auto written = write_motion(out, a.out, !a.asf.empty());
  std::printf("wrote %s (%d seed frames + %d generated, %s, %g fps)\n", a.out.c_str(), seed.frames(),
              out.frames() - seed.frames(), what.c_str(), out.fps());
  if (written.size() > 1) std::printf("wrote %s (skeleton)\n", written[1].c_str());
  return 0;
}

int run_repair(const RepairArgs& a) {
  check_motion_output(a.out);
  const Clip clip = pipeline::load_amc_clip(a.in, a.asf);
  const std::size_t dash = a.frames.find('-');
  const int first = std::atoi(a.frames.c_str()),
            last = dash == std::string::npos ? 0 : std::atoi(a.frames.c_str() + dash + 1);
  if (dash == std::string::npos || first < 1 || last < first)
    throw Error("--frames takes A-B (AMC frame numbers, 1-based, inclusive), not '" + a.frames + "'");
  const auto bones = split_list(a.missing);
  if (bones.empty()) throw Error("--missing needs bone names, comma-separated");
  Clip out;
  switch (repair_methods().at(a.method)) {
    case RepairMethod::linear:
      out = eval::repair_linear(clip, bones, first - 1, last - 1);
      break;
    case RepairMethod::cubic:
      out = eval::repair_cubic(clip, bones, first - 1, last - 1);
      break;
    case RepairMethod::model:
      out = generator::repair(generator::Model::load(a.model), clip, bones, first - 1, last - 1);
      break;
  }
  write_motion(out, a.out, true);
  std::printf("wrote %s (%zu bones repaired over frames %d-%d, %s)\n", a.out.c_str(), bones.size(), first, last,
              a.method.c_str());
  return 0;
}

}  // namespace motiongen::cli
