// `motiongen reproduce` as a library: the paper's experiments that the data
// allows, planned as ordinary motiongen command lines, run as child processes
// (a few side by side), then one report (DIR/report.md, DIR/index.html and
// DIR/results.md, the form of docs/results.md) from their outputs.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace motiongen::reproduce {

// The named presets of budgets and sizes (tiny: the test config).
enum class ReproduceMode { quick, full, tiny };

const char* mode_name(ReproduceMode mode);              // "quick", "full", "tiny"
ReproduceMode mode_from_name(const std::string& name);  // throws Error for another name

// Budgets and sizes of one reproduction mode.
struct ReproduceConfig {
  ReproduceMode mode = ReproduceMode::quick;
  double model_minutes = 0.5;  // time budget of each generator training
  double grid_minutes = 0.2;   // ... of each Table 1 model
  int epochs = 1000;           // upper bound; the budget stops training first
  int hidden = 240;            // units of the main models
  std::vector<int> grid_layers = {1, 2, 3}, grid_units = {120, 240, 480};
  int disc_repeats = 3;                  // CMU random splits
  std::string disc_grid = "quick";       // the nested evaluation's candidates (recognition::named_grid)
  bool disc_nested_hdm05 = true;         // the nested evaluation on HDM05 too (else CMU only)
  bool disc_variants = false;            // also ours (4 template sets), expmap + DBA templates and root motion
  bool walk_world_root_ablation = true;  // the walk model with a world-frame root
  bool slow_walk_ablations = true;       // the slow-walk recipe with one ingredient off
  int recon_stride = 2;                  // one-step reconstruction: every N-th frame
  int repair_cases = 2;
  double benchmark_minutes = 1.0;  // CMU-Mocap benchmark model's budget (0: a tiny model)

  static ReproduceConfig preset(ReproduceMode mode);
};

struct ReproduceSettings {
  std::string manifest;                      // MANIFEST.tsv of the data
  std::string out;                           // folder for models, results and the report
  std::string benchmark_data;                // "": prediction/cmu_mocap beside the manifest
  ReproduceMode mode = ReproduceMode::full;  // `reproduce` without --quick
  int threads = 2;                           // jobs side by side
  unsigned seed = 1;                         // of every training and split
  bool force = false;                        // retrain and rerun everything
  std::string executable;                    // the motiongen binary that runs the jobs
  std::string command;                       // the command line, as the report quotes it
};

struct ReproduceOutcome {
  std::string dir;   // absolute output folder
  std::string bank;  // DIR/bank/: the generator models of `run`
  std::size_t jobs = 0;
  std::size_t failed = 0;  // failed or skipped
};

// Plans, runs (progress on stderr) and reports. Throws Error when the
// manifest cannot be read or a job cannot be started.
ReproduceOutcome reproduce(const ReproduceSettings& settings);

}  // namespace motiongen::reproduce
