// A plan of a few finished jobs whose outputs are written by hand, for the
// report and results.md tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reproduce/job_names.h"
#include "reproduce/report.h"

namespace motiongen::reproduce {

class ReportFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("motiongen-report-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "results");
    std::filesystem::create_directories(dir_ / "disc-cmu-paper");
    ctx_.dir = dir_.string();
    ctx_.manifest = "/data/MANIFEST.tsv";
    ctx_.command = "motiongen reproduce --manifest /data/MANIFEST.tsv --out " + ctx_.dir + " --threads 2 --seed 1";
    ctx_.config = ReproduceConfig::preset(ReproduceMode::tiny);
    const std::string rollout = R"({"model": {"rmse_deg": [4.6049, 4.75], "mse": [0.05301, 0.067]}, )";
    const std::string baseline = R"({"rmse_deg": [5.0, 6.0], "mse": [0.06, 0.08]})";
    add(job_names::kGoalWalkResidual, "results/goal-walk-residual.json",
        rollout + R"("zero_velocity": )" + baseline + R"(, "constant_velocity": )" + baseline + R"(, "seed_mean": )" +
            baseline + R"(, "nearest_neighbour": )" + baseline + R"(, "horizons": [50, 100], "clips_used": [5, 4]})",
        {"eval", "generator", ctx_.dir + "/bank/walk.gen", "--style", "walk"});
    add(job_names::kTable5RunResidual, "results/table5-run-residual.json",
        R"({"mse": {"mean": 0.01234, "sd": 0.00201}, "rmse_deg": {"mean": 3.214, "sd": 0.5}, "per_clip": []})",
        {"eval", "reconstruction", ctx_.dir + "/bank/run.gen", "--style", "run"});
    add(job_names::kTable5WalkResidual, "results/table5-walk-residual.json", "", {"eval", "reconstruction"},
        JobStatus::failed);
    add(job_names::discriminator_eval(eval::Dataset::cmu, job_names::DiscriminatorVariant::paper),
        "disc-cmu-paper/summary.json",
        R"({"discriminator_paper": {"accuracy": {"mean": 0.6, "sd": 0.1}},
            "discriminator_calibrated": {"accuracy": {"mean": 0.9134, "sd": 0.0771}, "false_reject": 0.047, "unknown_reject": 0.91},
            "discriminator_closed_set": {"accuracy": {"mean": 0.953, "sd": 0.07}},
            "nn_dtw": {"accuracy": {"mean": 0.94, "sd": 0.05}}, "svm": {"accuracy": {"mean": 0.933, "sd": 0.04}},
            "crucial_joints": ["root", "lfemur"], "crucial_rule": "top 2"})",
        {"eval", "discriminator", "--out", ctx_.dir + "/disc-cmu-paper"});
    add(job_names::kBenchmarkCmuMocap, "results/benchmark-cmu-mocap.json",
        R"({"actions": {"walking": {"model": [0.3, 0.4, 0.6, 0.7, 0.7, 0.8], "zero_velocity": [0.4, 0.6, 0.8, 0.9, 1.0, 1.3]}},
            "mean": {"model": [0.3, 0.4, 0.6, 0.7, 0.7, 0.8], "zero_velocity": [0.4, 0.6, 0.8, 0.9, 1.0, 1.3]},
            "joint_error_3d": {"eight_sample": {"mean": {"model": [20.04, 40, 80, 90, 120, 150], "zero_velocity": [25.9, 49.4, 92.1, 111.8, 142.8, 178.6]}},
                               "whole_test_set": {"mean": {"model": null, "zero_velocity": [22.7, 43.3, 80.1, 96.1, 123.0, 163.7]}},
                               "published_8_action_means": {"ltd_8_sample": [11.3, 19.8, 36.9, 45.5, null, 92.7],
                                 "pgbig_whole_test_set": [7.6, 14.3, 29.0, 36.6, 50.9, 80.1]}}})",
        {"eval", "benchmark", "cmu-mocap", "--json"});
    std::filesystem::create_directories(dir_ / "disc-cmu-nested");
    const std::string methods =
        R"([{"method": "auto", "chosen_per_split": ["minirocket expmap w240/120 resampled 120"],
             "accuracy_per_split": [0.88], "accuracy_mean": 0.8812, "accuracy_sd": 0.099, "accuracy_pooled": 0.87,
             "closed_set_mean": 0.973, "known_rejected_mean": 0.107, "unknown_rejected_mean": 0.77,
             "auroc_mean": 0.913},
            {"method": "svm", "chosen_per_split": [], "accuracy_per_split": [0.947], "accuracy_mean": 0.947,
             "accuracy_sd": 0.0, "accuracy_pooled": 0.947, "closed_set_mean": 0.947, "known_rejected_mean": 0.0}])";
    add(job_names::discriminator_nested_eval(eval::Dataset::cmu), "disc-cmu-nested/summary.json",
        R"({"nested": {"methods": )" + methods + R"(}, "nested_leave_one_subject_out": {"methods": )" + methods + "}}",
        {"eval", "discriminator", "--out", ctx_.dir + "/disc-cmu-nested", "--auto", "quick"});
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  void add(const std::string& name, const std::string& output, const std::string& content,
           std::vector<std::string> args, JobStatus status = JobStatus::done) {
    Job job;
    job.name = name;
    job.args = std::move(args);
    job.creates = (dir_ / output).string();
    if (output.rfind("results/", 0) == 0) job.stdout_file = job.creates;
    job.status = status;
    if (!content.empty()) std::ofstream(job.creates) << content;
    plan_.experiments.push_back({job, "what it measures"});
  }

  std::string read(const std::string& name) const {
    std::ifstream in(dir_ / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  std::filesystem::path dir_;
  ReportContext ctx_;
  Plan plan_;
};

}  // namespace motiongen::reproduce
