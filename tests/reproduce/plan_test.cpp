// The plan as data: which experiments each preset holds, their command lines,
// dependencies, and the notes when the data lacks trials.
#include "reproduce/plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "motiongen/eval/protocols.h"
#include "motiongen/generator/generator.h"
#include "reproduce/job_names.h"

namespace motiongen::reproduce {
namespace {

PlanInputs all_data() {
  PlanInputs in;
  in.manifest = "/data/MANIFEST.tsv";
  in.benchmark_data = "/data/prediction/cmu_mocap";
  in.seed = 3;
  for (const auto* trials : {&eval::walk_trials().train, &eval::walk_trials().test, &eval::run_trials().train,
                             &eval::run_trials().test, &eval::slow_walk_test_trials(), &eval::leap_trials()})
    in.trials.insert(trials->begin(), trials->end());
  for (const auto& take : eval::table4_takes()) in.split_trials.push_back(take.trial);
  return in;
}

Plan plan_of(ReproduceMode mode, const PlanInputs& in = all_data()) {
  return build_plan(ReproduceConfig::preset(mode), Layout("/out"), in);
}

const Experiment* find(const Plan& plan, const std::string& name) {
  for (const Experiment& e : plan.experiments)
    if (e.job.name == name) return &e;
  return nullptr;
}

TEST(Plan, JobCountsPerPreset) {
  EXPECT_EQ(plan_of(ReproduceMode::tiny).experiments.size(), 63u);
  EXPECT_EQ(plan_of(ReproduceMode::quick).experiments.size(), 69u);
  EXPECT_EQ(plan_of(ReproduceMode::full).experiments.size(), 86u);
}

TEST(Plan, NamesAreUniqueAndDependenciesComeFirst) {
  for (const ReproduceMode mode : {ReproduceMode::quick, ReproduceMode::full, ReproduceMode::tiny}) {
    const Plan plan = plan_of(mode);
    std::set<std::string> seen;
    for (const Experiment& e : plan.experiments) {
      for (const std::string& after : e.job.after)
        EXPECT_TRUE(seen.count(after)) << e.job.name << " waits for " << after;
      EXPECT_TRUE(seen.insert(e.job.name).second) << e.job.name;
      EXPECT_FALSE(e.measures.empty()) << e.job.name;
      EXPECT_FALSE(e.job.creates.empty()) << e.job.name;
      EXPECT_EQ(e.job.creates.rfind("/out/", 0), 0u) << e.job.name;
    }
    EXPECT_TRUE(plan.notes.empty()) << plan.notes.front();
  }
}

TEST(Plan, TheDiscriminatorIsEvaluatedNestedWithTheModesGrid) {
  using eval::Dataset;
  const auto grid_of = [](const Experiment* e) {
    const auto& a = e->job.args;
    const auto at = std::find(a.begin(), a.end(), "--auto");
    return at == a.end() || at + 1 == a.end() ? std::string("none") : *(at + 1);
  };
  const Plan tiny = plan_of(ReproduceMode::tiny), quick = plan_of(ReproduceMode::quick),
             full = plan_of(ReproduceMode::full);
  ASSERT_TRUE(find(tiny, job_names::discriminator_nested_eval(Dataset::cmu)));
  EXPECT_EQ(grid_of(find(tiny, job_names::discriminator_nested_eval(Dataset::cmu))), "quick");
  EXPECT_FALSE(find(tiny, job_names::discriminator_nested_eval(Dataset::hdm05)));  // CI time
  ASSERT_TRUE(find(quick, job_names::discriminator_nested_eval(Dataset::hdm05)));
  EXPECT_EQ(grid_of(find(quick, job_names::discriminator_nested_eval(Dataset::hdm05))), "quick");
  ASSERT_TRUE(find(full, job_names::discriminator_nested_eval(Dataset::hdm05)));
  EXPECT_EQ(grid_of(find(full, job_names::discriminator_nested_eval(Dataset::cmu))), "full");
  // The settings-given runs are the paper's (and, in full, the variants, labelled as chosen on the splits).
  const auto paper = job_names::discriminator_eval(Dataset::cmu, job_names::DiscriminatorVariant::paper);
  const auto ours = job_names::discriminator_eval(Dataset::cmu, job_names::DiscriminatorVariant::ours);
  EXPECT_EQ(grid_of(find(quick, paper)), "off");
  EXPECT_FALSE(find(quick, ours));
  EXPECT_TRUE(find(full, ours));
}

TEST(Plan, QuickLeavesOutTheLongAblations) {
  const Plan quick = plan_of(ReproduceMode::quick);
  EXPECT_FALSE(find(quick, job_names::ablation_model(job_names::WalkAblation::world_root)));
  EXPECT_TRUE(find(quick, job_names::ablation_model(job_names::WalkAblation::no_rollout)));
  for (const auto ablation : job_names::slow_walk_ablations())
    EXPECT_FALSE(find(quick, job_names::ablation_eval(ablation)));
  const Plan tiny = plan_of(ReproduceMode::tiny);
  EXPECT_TRUE(find(tiny, job_names::ablation_model(job_names::WalkAblation::world_root)));
  EXPECT_TRUE(find(tiny, job_names::ablation_eval(job_names::SlowWalkAblation::no_tempo)));
}

TEST(Plan, CommandLines) {
  const Plan plan = plan_of(ReproduceMode::tiny);
  const Experiment* walk = find(plan, job_names::kGenWalkResidual);
  ASSERT_TRUE(walk);
  const std::vector<std::string> want = {"generator",
                                         "train",
                                         "--manifest",
                                         "/data/MANIFEST.tsv",
                                         "--style",
                                         "walk",
                                         "--trials",
                                         "35_04,35_05,35_06,35_07,35_08,35_09,35_10,35_11",
                                         "-o",
                                         "/out/bank/walk.gen",
                                         "--arch",
                                         "residual",
                                         "--seed",
                                         "3",
                                         "--threads",
                                         "1",
                                         "--max-minutes",
                                         "0.01",
                                         "--epochs",
                                         "1",
                                         "--layers",
                                         "2",
                                         "--hidden",
                                         "8"};
  EXPECT_EQ(walk->job.args, want);
  EXPECT_TRUE(walk->job.keep_across_builds);
  EXPECT_EQ(walk->job.reuse_key, "generator recipe " + std::to_string(generator::kRecipeVersion) + "\n");
  const Experiment* slow = find(plan, job_names::kGenSlowResidual);
  ASSERT_TRUE(slow);
  const std::vector<std::string> tail = {"--tempo", "0.8,1,1.25", "--mirror", "1", "--window", "120", "--lr", "3e-4"};
  EXPECT_TRUE(std::equal(tail.rbegin(), tail.rend(), slow->job.args.rbegin()));
  EXPECT_EQ(slow->job.args[3], "/out/data/MANIFEST.tsv");
  EXPECT_EQ(slow->job.args[7], "91_10-train,91_27-train,104_35-train");
  const Experiment* goal = find(plan, job_names::kGoalWalkResidual);
  ASSERT_TRUE(goal);
  EXPECT_EQ(goal->job.stdout_file, "/out/results/goal-walk-residual.json");
  EXPECT_EQ(goal->job.after, std::vector<std::string>{job_names::kGenWalkResidual});
  const Experiment* disc =
      find(plan, job_names::discriminator_eval(eval::Dataset::cmu, job_names::DiscriminatorVariant::paper));
  ASSERT_TRUE(disc);
  EXPECT_EQ(disc->job.creates, "/out/disc-cmu-paper/summary.json");
  const Experiment* bench = find(plan, job_names::kBenchmarkCmuMocap);
  ASSERT_TRUE(bench);
  EXPECT_EQ(bench->job.args.back(), "1");  // the tiny benchmark model: --max-train-files 1
}

TEST(Plan, MissingTrialsAreNotedAndTheirJobsLeftOut) {
  PlanInputs in = all_data();
  in.trials.erase("02_01");
  for (const auto& trial : eval::run_trials().train) in.trials.erase(trial);
  in.split_trials = {"91_10"};
  in.benchmark_data.clear();
  const Plan plan = plan_of(ReproduceMode::tiny, in);
  ASSERT_GE(plan.notes.size(), 4u);
  EXPECT_EQ(plan.notes[0], "held-out walks: 1 of its trials are not in the manifest (35_01,35_02,35_03,02_01,02_02)");
  EXPECT_EQ(plan.notes[1],
            "run training set: 7 of its trials are not in the manifest (09_01,09_02,09_03,09_04,09_05,09_06,09_07)");
  EXPECT_EQ(plan.notes[2], "Table 4: only 1 of the 5 long takes are in the manifest");
  EXPECT_EQ(plan.notes.back(), "CMU-Mocap benchmark: no prediction/cmu_mocap folder beside the manifest");
  EXPECT_FALSE(find(plan, job_names::kGenRunResidual));
  EXPECT_FALSE(find(plan, job_names::kTransitionsWalkRun));
  EXPECT_FALSE(find(plan, job_names::kGenUnevenResidual));
  EXPECT_FALSE(find(plan, job_names::kBenchmarkCmuMocap));
  const Experiment* slow = find(plan, job_names::kGenSlowResidual);
  ASSERT_TRUE(slow);
  EXPECT_EQ(slow->job.args[7], "91_10-train");
  const Experiment* goal = find(plan, job_names::kGoalWalkResidual);
  ASSERT_TRUE(goal);
  EXPECT_EQ(goal->job.args[8], "35_01,35_02,35_03,02_02");
}

TEST(Plan, JobsAndRecordRoundTrip) {
  Plan plan = plan_of(ReproduceMode::tiny);
  std::vector<Job> jobs = plan.jobs();
  ASSERT_EQ(jobs.size(), plan.experiments.size());
  jobs[2].status = JobStatus::failed;
  jobs[2].seconds = 4;
  plan.record(jobs);
  EXPECT_EQ(plan.experiments[2].job.status, JobStatus::failed);
  EXPECT_EQ(plan.experiments[2].job.seconds, 4);
}

}  // namespace
}  // namespace motiongen::reproduce
