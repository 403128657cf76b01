// The reproduction plan: a table of experiments, each an ordinary motiongen
// command line with its output, its dependencies and what it measures, built
// from the mode's preset and the trials the data holds.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "motiongen/reproduce/reproduce.h"
#include "reproduce/runner.h"

namespace motiongen::reproduce {

// Where the reproduction writes, under its output folder DIR.
struct Layout {
  explicit Layout(const std::string& dir);
  std::string dir;                  // absolute
  std::string results;              // DIR/results/: one JSON per evaluation
  std::string models;               // DIR/models/: models that are compared, not used by `run`
  std::string bank;                 // DIR/bank/: the generator models `run` uses
  std::string data;                 // DIR/data/: the long takes split in time, with their manifest
  std::string data_manifest;        // DIR/data/MANIFEST.tsv
  std::string discriminator_model;  // DIR/discriminator.disc
};

struct Experiment {
  Job job;               // name (job_names.h), title, command line, output, dependencies
  std::string measures;  // what its output measures
};

struct PlanInputs {
  std::string manifest;        // absolute MANIFEST.tsv
  std::string benchmark_data;  // absolute CMU-Mocap benchmark folder; "" when there is none
  unsigned seed = 1;
  std::set<std::string> trials;           // trial ids (SUBJECT_TRIAL) in the manifest
  std::vector<std::string> split_trials;  // the long takes written to DIR/data (Table 4)
};

struct Plan {
  std::vector<Experiment> experiments;
  std::vector<std::string> notes;  // what the data does not allow, and why

  std::vector<Job> jobs() const;
  // Takes the runner's statuses and times back (jobs in the plan's order).
  void record(const std::vector<Job>& run);
};

Plan build_plan(const ReproduceConfig& config, const Layout& layout, const PlanInputs& inputs);

}  // namespace motiongen::reproduce
