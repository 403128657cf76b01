// results.md: the measured figures in the form of docs/results.md. A summary
// table quotes the headline numbers, each with the JSON fields it was read
// from, the command that measures it and the commit; then the report's tables,
// each followed by its commands.
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <thread>
#include <utility>

#include "reproduce/format.h"
#include "reproduce/job_names.h"
#include "reproduce/report_document.h"

#ifndef MOTIONGEN_SOURCE_COMMIT
#define MOTIONGEN_SOURCE_COMMIT "unknown"
#endif

namespace motiongen::reproduce {

using eval::cell;
using namespace job_names;

const char* source_commit() { return MOTIONGEN_SOURCE_COMMIT; }

Document::Document(const ReportContext& ctx, const Plan& plan) : ctx_(ctx), plan_(plan) {}

void Document::heading(const std::string& text, int level) {
  report.heading(text, level);
  results.heading(text, level);
}

void Document::paragraph(const std::string& text) {
  report.paragraph(text);
  results.paragraph(text);
}

void Document::figure(const std::string& path, const std::string& caption) { report.figure(path, caption); }

namespace {

const Job* find_job(const Plan& plan, const std::string& name) {
  for (const Experiment& e : plan.experiments)
    if (e.job.name == name) return &e.job;
  return nullptr;
}

// Past this many jobs a table names them instead of quoting every command.
constexpr std::size_t kMostCommandsQuoted = 4;

}  // namespace

std::string Document::command_of(const std::string& name) const {
  const Job* job = find_job(plan_, name);
  if (!job) return "";
  std::string cmd = "motiongen";
  for (std::string arg : job->args) {
    for (std::size_t at = arg.find(ctx_.dir); at != std::string::npos; at = arg.find(ctx_.dir, at + 3))
      arg.replace(at, ctx_.dir.size(), "DIR");
    cmd += " " + (arg.find(' ') != std::string::npos || arg.empty() ? "'" + arg + "'" : arg);
  }
  return cmd;
}

void Document::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                     const std::string& caption, const std::vector<std::string>& jobs) {
  report.table(header, rows, caption);
  results.table(header, rows, caption);
  std::vector<std::string> measured;
  for (const std::string& name : jobs) {
    const Job* job = find_job(plan_, name);
    if (job && succeeded(job->status)) measured.push_back(name);
  }
  if (measured.empty()) return;
  std::string text = std::string("Measured at commit `") + source_commit() + "` by ";
  if (measured.size() <= kMostCommandsQuoted) {
    std::vector<std::string> commands;
    for (const std::string& name : measured) commands.push_back("`" + command_of(name) + "`");
    text += join(commands, "; ") + ".";
  } else {
    text += "the jobs " + join(measured, ", ") + " of `" + ctx_.command + "` (their command lines: DIR/logs/NAME.cmd).";
  }
  results.paragraph(text);
}

namespace {

// A value of a JSON document at a path such as "model.rmse_deg[0]"; NaN
// where the path is missing or not a number.
double lookup(const json& doc, const std::string& path) {
  const json* node = &doc;
  std::size_t pos = 0;
  while (pos < path.size()) {
    if (path[pos] == '.') ++pos;
    if (path[pos] == '[') {
      const std::size_t close = path.find(']', pos);
      const std::size_t index = std::strtoul(path.c_str() + pos + 1, nullptr, 10);
      if (close == std::string::npos || !node->is_array() || index >= node->size()) return std::nan("");
      node = &(*node)[index];
      pos = close + 1;
      continue;
    }
    const std::size_t end = path.find_first_of(".[", pos);
    const std::string key = path.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (!node->is_object() || !node->contains(key)) return std::nan("");
    node = &(*node)[key];
    pos = end == std::string::npos ? path.size() : end;
  }
  return num(*node);
}

// One quoted number: `scale` x the value at `path`, to `decimals` places.
struct Quote {
  std::string path;
  int decimals;
  double scale = 1;
};

// The summary table: each row's figure cell holds only the quoted numbers,
// and its "from" cell the file and fields of each, in the same order.
class Summary {
 public:
  Summary(const Document& doc, const Plan& plan, const Results& res, std::string dir)
      : doc_(doc), plan_(plan), res_(res), dir_(std::move(dir)) {}

  // Quotes from one or more jobs' outputs, joined by " / " (with `group`
  // set, groups of that many by "; "). Left out when a job or a number is
  // missing.
  void row(const std::string& what, const std::vector<std::pair<std::string, std::vector<Quote>>>& from,
           std::size_t group = 0) {
    std::vector<std::string> numbers, sources, commands;
    for (const auto& [name, quotes] : from) {
      const Job* job = find_job(plan_, name);
      const json doc = res_.get(name);
      if (!job || doc.is_null()) return;
      std::vector<std::string> fields;
      for (const Quote& q : quotes) {
        const double value = lookup(doc, q.path);
        if (!std::isfinite(value)) return;
        numbers.push_back(cell(q.scale * value, q.decimals));
        fields.push_back(q.scale == 1 ? q.path : format_g(q.scale) + " × " + q.path);
      }
      const std::string file = rel(dir_, job->stdout_file.empty() ? job->creates : job->stdout_file);
      sources.push_back("`" + file + "` " + join(fields, ", "));
      commands.push_back("`" + doc_.command_of(name) + "`");
    }
    std::string figure;
    for (std::size_t i = 0; i < numbers.size(); ++i)
      figure += (i == 0 ? "" : group && i % group == 0 ? "; " : " / ") + numbers[i];
    rows_.push_back(
        {what, figure, join(sources, "; "), join(commands, "; "), std::string("`") + source_commit() + "`"});
  }

  const std::vector<std::vector<std::string>>& rows() const { return rows_; }

 private:
  const Document& doc_;
  const Plan& plan_;
  const Results& res_;
  std::string dir_;
  std::vector<std::vector<std::string>> rows_;
};

std::vector<Quote> rollout_quotes(const json& j) {
  std::vector<Quote> quotes;
  for (std::size_t i = 0; i < j["horizons"].size(); ++i) {
    const std::string index = "[" + std::to_string(i) + "]";
    quotes.push_back({"model.rmse_deg" + index, 2});
    quotes.push_back({"model.mse" + index, 4});
  }
  return quotes;
}

std::string horizons_of(const json& j) {
  std::vector<std::string> horizons;
  for (const auto& h : j["horizons"]) horizons.push_back(std::to_string(h.get<int>()));
  return join(horizons, ", ");
}

void summary_rows(Summary& summary, const Results& res, const ReproduceConfig& c) {
  using eval::Dataset;
  // Nested: methods[0] is the overall choice ("auto").
  summary.row(
      "Discriminator, nested, HDM05 leave one actor out: auto, accepted and right mean / sd / pooled, closed "
      "set, known rejected, %; open-set AUROC",
      {{discriminator_nested_eval(Dataset::hdm05),
        {{"nested.methods[0].accuracy_mean", 1, 100},
         {"nested.methods[0].accuracy_sd", 1, 100},
         {"nested.methods[0].accuracy_pooled", 1, 100},
         {"nested.methods[0].closed_set_mean", 1, 100},
         {"nested.methods[0].known_rejected_mean", 1, 100},
         {"nested.open_set.auroc_mean", 3}}}});
  summary.row(
      "Discriminator, nested, CMU random splits: auto, accepted and right mean / sd, closed set, known "
      "rejected, unknown rejected, %; AUROC",
      {{discriminator_nested_eval(Dataset::cmu),
        {{"nested.methods[0].accuracy_mean", 1, 100},
         {"nested.methods[0].accuracy_sd", 1, 100},
         {"nested.methods[0].closed_set_mean", 1, 100},
         {"nested.methods[0].known_rejected_mean", 1, 100},
         {"nested.methods[0].unknown_rejected_mean", 1, 100},
         {"nested.methods[0].auroc_mean", 3}}}});
  summary.row(
      "Discriminator, nested, CMU leave one subject out: auto, accepted and right mean / sd / pooled, closed "
      "set, %",
      {{discriminator_nested_eval(Dataset::cmu),
        {{"nested_leave_one_subject_out.methods[0].accuracy_mean", 1, 100},
         {"nested_leave_one_subject_out.methods[0].accuracy_sd", 1, 100},
         {"nested_leave_one_subject_out.methods[0].accuracy_pooled", 1, 100},
         {"nested_leave_one_subject_out.methods[0].closed_set_mean", 1, 100}}}});
  for (const Dataset ds : {Dataset::cmu, Dataset::hdm05})
    for (const DiscriminatorVariant v : discriminator_variants())
      summary.row(std::string("Discriminator, settings given (not nested), ") + (ds == Dataset::cmu ? "CMU" : "HDM05") +
                      " (" + variant_name(v) +
                      "): accepted and right (calibrated rule) mean / sd, closed set, 1-NN-DTW, RBF-SVM, %",
                  {{discriminator_eval(ds, v),
                    {{"discriminator_calibrated.accuracy.mean", 1, 100},
                     {"discriminator_calibrated.accuracy.sd", 1, 100},
                     {"discriminator_closed_set.accuracy.mean", 1, 100},
                     {"nn_dtw.accuracy.mean", 1, 100},
                     {"svm.accuracy.mean", 1, 100}}}});
  for (int L : c.grid_layers)
    for (int U : c.grid_units)
      summary.row("Table 1, " + std::to_string(L) + " x " + std::to_string(U) +
                      ": R² training walks / R² held-out walks / MSE held-out walks",
                  {{table1_eval(L, U, false), {{"r2", 3}}}, {table1_eval(L, U, true), {{"r2", 3}, {"mse.mean", 5}}}});
  const std::pair<const char*, const char*> rollouts[] = {
      {kGoalWalkResidual, "Generator, held-out walks, residual, first seed"},
      {kGoalWalkResidualSeed2, "Generator, held-out walks, residual, second seed"},
      {kGoalWalkPaper, "Generator, held-out walks, paper architecture"},
      {kGoalSlowResidual, "Generator, slow walks of new subjects, residual, first seed"},
      {kGoalSlowResidualSeed2, "Generator, slow walks of new subjects, residual, second seed"},
      {kGoalSlowPaper, "Generator, slow walks of new subjects, paper architecture"},
      {kTable4SlowResidual, "Table 4, slow walk, residual"},
      {kTable4SlowPaper, "Table 4, slow walk, paper architecture"},
      {kTable4UnevenResidual, "Table 4, uneven terrain, residual"},
      {kTable4UnevenPaper, "Table 4, uneven terrain, paper architecture"}};
  for (const auto& [name, label] : rollouts) {
    const json j = res.get(name);
    if (j.is_null()) continue;
    summary.row(std::string(label) + ": model RMSE deg / normalised MSE at h = " + horizons_of(j) + " frames",
                {{name, rollout_quotes(j)}}, 2);
  }
  const std::pair<const char*, const char*> reconstructions[] = {{kTable5WalkResidual, "walk, residual"},
                                                                 {kTable5WalkPaper, "walk, paper architecture"},
                                                                 {kTable5RunResidual, "run, residual"},
                                                                 {kTable5RunPaper, "run, paper architecture"}};
  for (const auto& [name, label] : reconstructions)
    summary.row(std::string("Table 5, ") + label + ": normalised MSE mean / sd; RMSE deg mean / sd",
                {{name, {{"mse.mean", 4}, {"mse.sd", 4}, {"rmse_deg.mean", 2}, {"rmse_deg.sd", 2}}}}, 2);
  for (const char* name : {kTransitionsWalkRun, kTransitionsRunWalk})
    summary.row(std::string("Transitions (") + name +
                    "): real 99th percentile (deg/frame) / seams within (%) / naive cuts within (%)",
                {{name,
                  {{"real_p99_deg_per_frame", 2},
                   {"seams_within_real_range", 0, 100},
                   {"naive_cut_within_real_range", 0, 100}}}});
  const json repair = res.get(kRepairWalk);
  if (!repair.is_null())
    for (std::size_t i = 0; i < repair["cells"].size(); ++i) {
      const json& cl = repair["cells"][i];
      const std::string at = "cells[" + std::to_string(i) + "].";
      summary.row("Repair, gap " + std::to_string(cl.value("gap", 0)) + " frames, " +
                      std::to_string(cl.value("joints", 0)) + " joints: RMSE deg model / linear / cubic spline",
                  {{kRepairWalk, {{at + "model", 2}, {at + "linear", 2}, {at + "cubic", 2}}}});
    }
  const json bench = res.get(kBenchmarkCmuMocap);
  if (!bench.is_null() && bench.contains("mean")) {
    std::vector<Quote> quotes;
    const std::size_t n = bench["mean"].value("model", json::array()).size();
    for (const char* method : {"model", "zero_velocity"})
      for (std::size_t i = 0; i < n; ++i)
        quotes.push_back({std::string("mean.") + method + "[" + std::to_string(i) + "]", 3});
    summary.row(
        "CMU-Mocap benchmark, 6-action mean Euler L2 at 80 / 160 / 320 / 400 / 560 / 1000 ms: model; zero-velocity",
        {{kBenchmarkCmuMocap, quotes}}, n);
    std::vector<Quote> quotes_3d;
    for (const char* method : {"model", "zero_velocity"})
      for (std::size_t i = 0; i < n; ++i)
        quotes_3d.push_back(
            {std::string("joint_error_3d.whole_test_set.mean.") + method + "[" + std::to_string(i) + "]", 1});
    summary.row(
        "CMU-Mocap benchmark, 3D joint error (LTD's skeleton units), whole test set, 6-action mean at 80 / 160 / 320 / "
        "400 / 560 / 1000 ms: model; zero-velocity",
        {{kBenchmarkCmuMocap, quotes_3d}}, n);
  }
}

}  // namespace

std::string results_markdown(const ReportContext& ctx, const Plan& plan, const Results& res, const eval::Report& body) {
  Document quoting(ctx, plan);
  Summary summary(quoting, plan, res, ctx.dir);
  summary_rows(summary, res, ctx.config);
  eval::Report head;
  head.heading("Results", 1);
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  head.paragraph(
      std::string("Measured by `motiongen reproduce` (mode ") + mode_name(ctx.config.mode) + ", seed " +
      std::to_string(ctx.seed) + ") at commit `" + source_commit() + "` on " +
      std::to_string(std::thread::hardware_concurrency()) + " cores, " + date + ". Data: " + ctx.manifest +
      ". This page is DIR/results.md of the run below (DIR: its `--out` folder); copy it to docs/results.md. "
      "Each figure comes with the command that measures it (DIR as above; every job's exact command line is in "
      "DIR/logs/NAME.cmd) and the commit it was measured at.");
  head.code(ctx.command);
  head.heading("Measured figures");
  head.table({"what", "figure", "from", "command", "commit"}, summary.rows(),
             "Headline figures; \"from\" names the output file (under DIR) and the fields each number is read from, in "
             "order.");
  return head.markdown() + body.markdown();
}

}  // namespace motiongen::reproduce
