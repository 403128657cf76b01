// The names of the reproduction's jobs, shared by the plan (which makes them)
// and the report (which reads their outputs by name). A job's name is also the
// stem of its log, its result file (DIR/results/NAME.json) or its output
// folder (DIR/NAME/ for the discriminator evaluations).
#pragma once

#include <string>
#include <vector>

#include "motiongen/eval/protocols.h"

namespace motiongen::reproduce::job_names {

// --- Discriminator (Section 2) ---

// The configurations evaluated on each database.
enum class DiscriminatorVariant { paper, ours, expmap_dba, expmap_dba_w300, root_motion };
const char* variant_name(DiscriminatorVariant variant);             // "paper", "default", "expmap-dba", ...
const std::vector<DiscriminatorVariant>& discriminator_variants();  // in the report's order

// "disc-cmu-paper": writes DIR/disc-cmu-paper/summary.json (and figures).
std::string discriminator_eval(eval::Dataset dataset, DiscriminatorVariant variant);
// "disc-cmu-nested": the nested protocol (every setting and the method chosen
// inside each outer training split), DIR/disc-cmu-nested/summary.json.
std::string discriminator_nested_eval(eval::Dataset dataset);
inline constexpr const char* kDiscriminatorModel = "disc-model";

// --- Generator trainings (Section 3) ---

inline constexpr const char* kGenWalkResidual = "gen-walk-residual";
inline constexpr const char* kGenWalkResidualSeed2 = "gen-walk-residual-seed2";
inline constexpr const char* kGenWalkPaper = "gen-walk-paper";
inline constexpr const char* kGenRunResidual = "gen-run-residual";
inline constexpr const char* kGenRunPaper = "gen-run-paper";
inline constexpr const char* kGenSlowResidual = "gen-slow-residual";
inline constexpr const char* kGenSlowResidualSeed2 = "gen-slow-residual-seed2";
inline constexpr const char* kGenSlowPaper = "gen-slow-paper";
inline constexpr const char* kGenUnevenResidual = "gen-uneven-residual";
inline constexpr const char* kGenUnevenPaper = "gen-uneven-paper";

// Table 1: "grid-2x240" trains, "table1-2x240-train" / "-test" score it.
std::string grid_model(int layers, int units);
std::string table1_eval(int layers, int units, bool held_out);

// --- Rollouts against the baselines (eval generator) ---

inline constexpr const char* kGoalWalkResidual = "goal-walk-residual";
inline constexpr const char* kGoalWalkResidualSeed2 = "goal-walk-residual-seed2";
inline constexpr const char* kGoalWalkPaper = "goal-walk-paper";
inline constexpr const char* kGoalSlowResidual = "goal-slow-residual";
inline constexpr const char* kGoalSlowResidualSeed2 = "goal-slow-residual-seed2";
inline constexpr const char* kGoalSlowPaper = "goal-slow-paper";

// The walk recipe with one ingredient off: "ablation-no-rollout" trains,
// "goal-walk-no-rollout" scores it.
enum class WalkAblation { no_rollout, full_rate, absolute, no_clipping, world_root };
const char* ablation_name(WalkAblation ablation);
const std::vector<WalkAblation>& walk_ablations();
std::string ablation_model(WalkAblation ablation);
std::string ablation_eval(WalkAblation ablation);

// The slow-walk recipe with one ingredient off: "ablation-slow-no-tempo"
// trains, "goal-slow-no-tempo" scores it.
enum class SlowWalkAblation { world_root, no_tempo, no_mirror, short_window };
const char* ablation_name(SlowWalkAblation ablation);
const std::vector<SlowWalkAblation>& slow_walk_ablations();
std::string ablation_model(SlowWalkAblation ablation);
std::string ablation_eval(SlowWalkAblation ablation);

// Table 4: the long takes split in time.
inline constexpr const char* kTable4SlowResidual = "table4-slow-residual";
inline constexpr const char* kTable4SlowPaper = "table4-slow-paper";
inline constexpr const char* kTable4UnevenResidual = "table4-uneven-residual";
inline constexpr const char* kTable4UnevenPaper = "table4-uneven-paper";

// Table 5 and Figs. 8/9: one-step reconstruction.
inline constexpr const char* kTable5WalkResidual = "table5-walk-residual";
inline constexpr const char* kTable5WalkPaper = "table5-walk-paper";
inline constexpr const char* kTable5RunResidual = "table5-run-residual";
inline constexpr const char* kTable5RunPaper = "table5-run-paper";
inline constexpr const char* kFig9RunLeap = "fig9-run-leap";

// Transitions, repair and the CMU-Mocap benchmark.
inline constexpr const char* kTransitionsWalkRun = "transitions-walk-run";
inline constexpr const char* kTransitionsRunWalk = "transitions-run-walk";
inline constexpr const char* kRepairWalk = "repair-walk";
inline constexpr const char* kBenchmarkCmuMocap = "benchmark-cmu-mocap";

}  // namespace motiongen::reproduce::job_names
