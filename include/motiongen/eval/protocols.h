// The evaluation protocols as data: which styles, performers and trials each
// experiment uses and what its splits measure. Written once here; the CLI,
// the reproduction plan, benchmarks and tests read them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace motiongen::eval {

// --- Discriminator protocols (Section 2 of the paper) ---

// The two databases the discriminator is evaluated on.
enum class Dataset { cmu, hdm05 };

const char* dataset_name(Dataset d);                 // "cmu", "hdm05"
Dataset dataset_from_name(const std::string& name);  // throws std::invalid_argument
const std::vector<std::string>& dataset_names();     // {"cmu", "hdm05"}
std::string manifest_dataset(Dataset d);             // the MANIFEST.tsv dataset column: "CMU", "HDM05"

// The known styles of each database (the rest of its clips are unknown ones).
const std::vector<std::string>& cmu_styles();    // walk, slow walk, run, run/jog, jump, forward jump
const std::vector<std::string>& hdm05_styles();  // deposit ... throw (10 classes)
const std::vector<std::string>& known_styles(Dataset d);

// HDM05's four actors (leave-one-actor-out and the open-set runs).
const std::vector<std::string>& hdm05_actors();  // bd, bk, dg, mm

// CMU: random 70/30 splits by trial (how many by default), plus
// leave-one-subject-out on the styles with at least this many subjects.
constexpr int kCmuRandomSplits = 10;
constexpr std::size_t kCmuMinSubjectsForLoso = 2;
constexpr std::size_t kCmuMinStylesForLoso = 2;

// What the splits of each protocol measure (written into summary.json).
const char* what_the_splits_measure(Dataset d);

// Fig. 5: the templates of one bone for two styles, CMU only.
const std::vector<std::string>& template_figure_styles();  // run/jog, walk
constexpr const char* kTemplateFigureBone = "rhumerus";

// --- Generator experiments (Section 3) on CMU trial ids (SUBJECT_TRIAL) ---

struct TrialSplit {
  std::vector<std::string> train, test;
};
const TrialSplit& walk_trials();                          // subject 35's walks; test adds subject 02's
const TrialSplit& run_trials();                           // subject 09's runs
const std::vector<std::string>& slow_walk_test_trials();  // slow walks of subjects not trained on
const std::vector<std::string>& leap_trials();            // run -> leap (Fig. 9)

// Long takes split in time for Table 4: the first part trains, the last tests.
struct TimeSplitTake {
  std::string style, trial;  // e.g. "slow walk", "91_10"
};
const std::vector<TimeSplitTake>& table4_takes();
constexpr double kTimeSplitTrainFraction = 0.7;  // first 70 % trains
constexpr int kTimeSplitGapFrames = 240;         // one window (the paper's) between the parts

// The styles of the discriminator model the Fig. 1 pipeline (`run`) is shown with.
const std::vector<std::string>& pipeline_styles();  // walk, slow walk, run

}  // namespace motiongen::eval
