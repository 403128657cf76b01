// `motiongen reproduce`: arguments -> settings -> the reproduce library
// (src/reproduce/) -> where the report, the bank and the discriminator are.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "motiongen/reproduce/reproduce.h"

namespace motiongen::cli {
namespace {

struct ReproduceArgs {
  reproduce::ReproduceSettings settings;
  bool quick = false;
  std::string mode;  // hidden --mode: a preset by name (the tests' tiny one)
};

int run_reproduce(ReproduceArgs& a) {
  reproduce::ReproduceSettings& s = a.settings;
  s.mode = !a.mode.empty() ? reproduce::mode_from_name(a.mode)
           : a.quick       ? reproduce::ReproduceMode::quick
                           : reproduce::ReproduceMode::full;
  s.executable = std::filesystem::canonical("/proc/self/exe").string();
  s.command = "motiongen reproduce --manifest " + s.manifest + " --out " + s.out + (a.quick ? " --quick" : "") +
              " --threads " + std::to_string(s.threads) + " --seed " + std::to_string(s.seed);
  const reproduce::ReproduceOutcome outcome = reproduce::reproduce(s);
  std::printf("report: %s/index.html (and report.md)\nbank: %s\ndiscriminator: %s/discriminator.disc\n",
              outcome.dir.c_str(), outcome.bank.c_str(), outcome.dir.c_str());
  if (outcome.failed) {
    print_error(std::to_string(outcome.failed) + " of " + std::to_string(outcome.jobs) +
                " jobs failed or were skipped; see " + outcome.dir + "/logs");
    return 1;
  }
  return 0;
}

}  // namespace

void add_reproduce(CLI::App& app, Registry& registry) {
  auto a = std::make_shared<ReproduceArgs>();
  reproduce::ReproduceSettings& s = a->settings;
  CLI::App* r = app.add_subcommand(
      "reproduce", "Train what is needed, run every experiment of the paper our data allows, write a report");
  r->add_option("--manifest", s.manifest, "MANIFEST.tsv of the data (e.g. ../shared/mocap/MANIFEST.tsv)")->required();
  r->add_option("--out", s.out, "folder for models, results and the report")->required();
  r->add_flag("--quick", a->quick, "short time budgets (under 10 minutes on 2 cores)");
  r->add_option("--threads", s.threads, "jobs side by side (default " + std::to_string(s.threads) + ")")
      ->check(CLI::PositiveNumber);
  r->add_option("--seed", s.seed, "seed of every training and split (default " + std::to_string(s.seed) + ")");
  r->add_option("--benchmark-data", s.benchmark_data,
                "CMU-Mocap benchmark folder (default: prediction/cmu_mocap beside the manifest)");
  r->add_flag("--force", s.force, "retrain and rerun everything (default: reuse what an earlier run made)");
  std::vector<std::string> modes;
  for (const auto mode :
       {reproduce::ReproduceMode::quick, reproduce::ReproduceMode::full, reproduce::ReproduceMode::tiny})
    modes.push_back(reproduce::mode_name(mode));
  r->add_option("--mode", a->mode, "")->group("")->check(CLI::IsMember(modes));
  registry.commands.emplace_back(r, [a] { return run_reproduce(*a); });
}

}  // namespace motiongen::cli
