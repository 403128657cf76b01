// `motiongen reproduce`: the paper's experiments that our data allows, as a
// plan of jobs (each one an ordinary motiongen command line, run as a child
// process, two side by side), then one report from their outputs.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace motiongen::cli {

// Budgets and sizes of one reproduction mode (tiny: the test config).
struct ReproduceConfig {
  std::string mode;                       // quick, full or tiny
  double model_minutes = 0.5;             // time budget of each generator training
  double grid_minutes = 0.2;              // ... of each Table 1 model
  int epochs = 1000;                      // upper bound; the budget stops training first
  int hidden = 240;                       // units of the main models
  std::vector<int> grid_layers = {1, 2, 3}, grid_units = {120, 240, 480};
  int disc_repeats = 3;                   // CMU random splits
  bool disc_variants = false;             // also expmap + DBA templates
  int recon_stride = 2;                   // one-step reconstruction: every N-th frame
  int repair_cases = 2;
  double benchmark_minutes = 1.0;         // CMU-Mocap benchmark model's budget (0: a tiny model)
  static ReproduceConfig make(const std::string& mode);
};

struct Job {
  std::string name;                       // also the stem of its log and output files
  std::string title;                      // progress text
  std::vector<std::string> args;          // motiongen arguments
  std::string stdout_file;                // "" : stdout goes to the log
  std::string creates;                    // the file whose presence means done
  std::vector<std::string> after;         // jobs that must succeed first
  bool keep_across_builds = false;        // trained models: reused after a rebuild; results: rerun
  // Filled in by the runner:
  std::string status;                     // done, reused, failed, skipped
  double seconds = 0;
  // keep_across_builds jobs: what else must match the last run for reuse
  // (generator trainings: the version of the default recipe).
  std::string reuse_key;
};

// Runs the jobs (at most `parallel` at once) in dependency order, each as
// `exe args...` with stdout into its file (atomically) and stderr into
// DIR/logs/NAME.log. A job whose `creates` file exists and whose command
// line (and, unless keep_across_builds, the build of motiongen; if it is, its
// reuse_key) is the one
// recorded last time is reused unless `force`.
void run_jobs(std::vector<Job>& jobs, const std::string& exe, const std::string& dir, int parallel, bool force);

struct ReproduceContext {
  std::string dir, manifest, benchmark_data, command;
  unsigned seed = 1;
  ReproduceConfig config;
  double seconds = 0;
  std::vector<std::string> notes;         // what could not be reproduced, and why
};

// Reads the jobs' outputs and writes DIR/report.md and DIR/index.html (and the
// figures under DIR/figures/).
void write_reproduction_report(const ReproduceContext& ctx, const std::vector<Job>& jobs);

}  // namespace motiongen::cli
