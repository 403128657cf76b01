// The presets and the whole reproduction: derived data, plan, jobs, report.
#include "motiongen/reproduce/reproduce.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "motiongen/eval/protocols.h"
#include "motiongen/mocap/dataset.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/manifest.h"
#include "reproduce/format.h"
#include "reproduce/lock.h"
#include "reproduce/plan.h"
#include "reproduce/report.h"
#include "reproduce/runner.h"
#include "reproduce/time_splits.h"

namespace motiongen::reproduce {

const char* mode_name(ReproduceMode mode) {
  switch (mode) {
    case ReproduceMode::quick:
      return "quick";
    case ReproduceMode::full:
      return "full";
    case ReproduceMode::tiny:
      return "tiny";
  }
  return "?";
}

ReproduceMode mode_from_name(const std::string& name) {
  for (const ReproduceMode mode : {ReproduceMode::quick, ReproduceMode::full, ReproduceMode::tiny})
    if (name == mode_name(mode)) return mode;
  throw Error("unknown reproduction mode '" + name + "'");
}

ReproduceConfig ReproduceConfig::preset(ReproduceMode mode) {
  ReproduceConfig c;  // the member defaults are the quick budgets
  c.mode = mode;
  switch (mode) {
    case ReproduceMode::quick:  // under 10 minutes on 2 cores
      c.walk_world_root_ablation = false;
      c.slow_walk_ablations = false;
      break;
    case ReproduceMode::full:
      c.model_minutes = 5;
      c.grid_minutes = 2.5;
      c.disc_repeats = 10;
      c.disc_grid = "full";
      c.disc_variants = true;
      c.recon_stride = 1;
      c.repair_cases = 4;
      c.benchmark_minutes = 60;  // the benchmark recipe's (200 epochs end it sooner)
      break;
    case ReproduceMode::tiny:  // the test config: seconds, not minutes
      c.model_minutes = 0.01;
      c.grid_minutes = 0.01;
      c.epochs = 1;
      c.hidden = 8;
      c.grid_layers = {1, 2};
      c.grid_units = {4, 8};
      c.disc_repeats = 1;
      c.disc_nested_hdm05 = false;
      c.recon_stride = 16;
      c.repair_cases = 1;
      c.benchmark_minutes = 0;
      break;
  }
  return c;
}

ReproduceOutcome reproduce(const ReproduceSettings& settings) {
  namespace fs = std::filesystem;
  const auto start = std::chrono::steady_clock::now();
  ReportContext ctx;
  ctx.config = ReproduceConfig::preset(settings.mode);
  const ReproduceConfig& c = ctx.config;
  const Layout layout(fs::absolute(settings.out).lexically_normal().string());
  ctx.dir = layout.dir;
  const FolderLock lock(layout.dir);  // before anything is written: a second run into DIR refuses
  ctx.manifest = fs::absolute(settings.manifest).lexically_normal().string();
  ctx.seed = settings.seed;
  ctx.command = settings.command;
  const Manifest manifest = load_manifest(ctx.manifest);
  std::string bench = settings.benchmark_data;
  if (bench.empty()) bench = (fs::path(manifest.root) / "prediction" / "cmu_mocap").string();
  std::error_code ec;
  PlanInputs inputs;
  inputs.manifest = ctx.manifest;
  inputs.seed = settings.seed;
  inputs.benchmark_data =
      fs::is_directory(fs::path(bench) / "test", ec) ? fs::absolute(bench).lexically_normal().string() : "";
  fs::create_directories(layout.results);
  fs::create_directories(layout.models);
  fs::create_directories(layout.bank);
  for (const auto& row : manifest.rows)
    if (!row.trial.empty()) inputs.trials.insert(trial_id(row));
  inputs.split_trials = write_time_splits(manifest, eval::table4_takes(), layout.data);

  Plan plan = build_plan(c, layout, inputs);
  std::vector<Job> jobs = plan.jobs();
  std::fprintf(stderr,
               "reproduce (%s): %zu jobs, %d side by side, models trained under %s min each (Table 1: %s min)\n",
               mode_name(c.mode), jobs.size(), settings.threads, format_g(c.model_minutes).c_str(),
               format_g(c.grid_minutes).c_str());
  RunSettings run;
  run.executable = settings.executable;
  run.dir = layout.dir;
  run.parallel = settings.threads;
  run.force = settings.force;
  // The build: the executable and the torch module beside it.
  run.build_files = {settings.executable,
                     (fs::path(settings.executable).parent_path() / "libmotiongen_torch_commands.so").string()};
  run_jobs(jobs, run);
  plan.record(jobs);
  ctx.notes = plan.notes;
  ctx.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_reproduction_report(ctx, plan);

  ReproduceOutcome outcome;
  outcome.dir = layout.dir;
  outcome.bank = layout.bank;
  outcome.jobs = jobs.size();
  for (const Job& job : jobs) outcome.failed += missing(job.status);
  return outcome;
}

}  // namespace motiongen::reproduce
