// `motiongen eval discriminator`: the evaluation protocol in one run.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "eval/discriminator_eval.h"
#include "mocap/error.h"
#include "mocap/io.h"
#include "mocap/manifest.h"

namespace motiongen::cli {
namespace {

struct EvalArgs {
  std::string manifest, dataset, out, method = "paper", features = "euler";
  unsigned seed = 1;
  int repeats = 10, threads = 0, window = 120, stride = 60, band = 3, min_crucial = 17;
  double crucial_threshold = 0.995;
};

int run_eval(const EvalArgs& a) {
  const Manifest m = load_manifest(a.manifest);
  std::vector<std::string> styles;
  DatasetFilter known_filter, all_filter;
  if (a.dataset == "cmu") {
    styles = {"walk", "slow walk", "run", "run/jog", "jump", "forward jump"};
    known_filter.dataset = all_filter.dataset = "CMU";
  } else {
    styles = {"deposit", "elbow", "grab", "hop", "jog", "lie", "rotate", "sneak", "squat", "throw"};
    known_filter.dataset = all_filter.dataset = "HDM05";
  }
  known_filter.styles = styles;
  auto known = load_dataset(m, m.root, known_filter);
  std::vector<DatasetClip> unknown;
  if (a.dataset == "cmu") {
    for (auto& c : load_dataset(m, m.root, all_filter))
      if (std::find(styles.begin(), styles.end(), c.row->style) == styles.end()) unknown.push_back(std::move(c));
  }
  discriminator::Settings s;
  s.method = a.method == "dba" ? discriminator::TemplateMethod::dba : discriminator::TemplateMethod::paper;
  s.features = features::kind_from_name(a.features);
  s.threads = a.threads;
  s.window = a.window;
  s.stride = a.stride;
  s.band_radius = a.band;
  s.crucial_threshold = a.crucial_threshold;
  s.min_crucial_joints = a.min_crucial;
  std::vector<eval::Split> splits;
  if (a.dataset == "cmu") {
    splits = eval::random_splits(known, styles, a.repeats, a.seed);
  } else {
    splits = eval::leave_one_subject_out(known, {"bd", "bk", "dg", "mm"});
  }
  auto log = [](const std::string& msg) { std::fprintf(stderr, "%s\n", msg.c_str()); };
  eval::DiscriminatorReport rep = eval::evaluate_discriminator(known, unknown, styles, splits, s, log);
  rep.dataset = a.dataset;
  if (a.dataset == "hdm05") rep.open_set = eval::leave_one_style_out(known, styles, {"bd", "bk", "dg", "mm"}, s, log);
  std::filesystem::create_directories(a.out);
  const std::string summary = a.out + "/summary.json";
  write_file_atomic(summary, eval::report_json(rep) + "\n");
  std::printf("wrote %s\n", summary.c_str());
  return 0;
}

}  // namespace

void add_eval(CLI::App& app, Registry& registry) {
  CLI::App* group = app.add_subcommand("eval", "Evaluation protocols");
  group->require_subcommand(1);
  auto a = std::make_shared<EvalArgs>();
  CLI::App* ed = group->add_subcommand("discriminator", "Discriminator accuracy, rejection and baselines on CMU or HDM05");
  ed->add_option("--manifest", a->manifest, "MANIFEST.tsv")->required();
  ed->add_option("--dataset", a->dataset, "cmu or hdm05")->required()->check(CLI::IsMember({"cmu", "hdm05"}));
  ed->add_option("--out", a->out, "output folder")->required();
  ed->add_option("--seed", a->seed, "seed of the random splits (default 1)");
  ed->add_option("--repeats", a->repeats, "random splits for CMU (default 10)");
  ed->add_option("--template", a->method, "paper or dba")->check(CLI::IsMember({"paper", "dba"}));
  ed->add_option("--features", a->features, "euler or expmap")->check(CLI::IsMember({"euler", "expmap"}));
  ed->add_option("--window", a->window, "window frames");
  ed->add_option("--stride", a->stride, "stride frames");
  ed->add_option("--band", a->band, "DTW band radius (default 3)");
  ed->add_option("--crucial-threshold", a->crucial_threshold, "Alg. 2 threshold (default 0.995)");
  ed->add_option("--min-crucial", a->min_crucial, "joints taken when too few reach the threshold (default 17)");
  ed->add_option("--threads", a->threads, "threads (default: all cores)");
  registry.commands.emplace_back(ed, [a] { return run_eval(*a); });
}

}  // namespace motiongen::cli
