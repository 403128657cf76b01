// The reproduction report: every table from the jobs' own JSON outputs (so it
// carries exactly the numbers the evaluation commands print), next to the
// paper's numbers, with figures drawn by gnuplot. The discriminator and
// benchmark sections live here, the generator's in report_generator.cpp.
#include "reproduce/report.h"

#include <cmath>
#include <ctime>
#include <filesystem>
#include <thread>

#include "motiongen/eval/plots.h"
#include "motiongen/eval/protocols.h"
#include "motiongen/mocap/io.h"
#include "reproduce/job_names.h"
#include "reproduce/report_document.h"

namespace motiongen::reproduce {

namespace fs = std::filesystem;
using eval::cell;
using eval::percent;
using namespace job_names;

Results::Results(const Plan& plan) {
  for (const Experiment& e : plan.experiments) {
    const Job& j = e.job;
    if (!succeeded(j.status)) continue;
    try {
      parsed_[j.name] = json::parse(read_file(!j.stdout_file.empty() ? j.stdout_file : j.creates));
    } catch (const std::exception&) {
    }
  }
}

json Results::get(const std::string& name) const {
  const auto it = parsed_.find(name);
  return it == parsed_.end() ? json(nullptr) : it->second;
}

double num(const json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }
double at(const json& j, std::initializer_list<const char*> path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return std::nan("");
    p = &(*p)[k];
  }
  return num(*p);
}
std::string pm(double m, double sd, int d) { return std::isfinite(m) ? cell(m, d) + " ± " + cell(sd, d) : "-"; }
std::string rel(const std::string& dir, const std::string& path) { return fs::relative(path, dir).generic_string(); }

namespace {

// The paper's Table 2 (Liu & Wu 2023).
const char* const kPaperCrucial =
    "root, lfemur, ltibia, lfoot, rfemur, rtibia, rfoot, lowerback, upperback, thorax, lowerneck, "
    "upperneck, head, lhumerus, lradius, rhumerus, rradius";

std::string describe(eval::Dataset ds, DiscriminatorVariant v) {
  switch (v) {
    case DiscriminatorVariant::paper:
      return "the paper's: Euler + Alg. 1, one template";
    case DiscriminatorVariant::ours:
      return "ours: Euler + Alg. 1, 4 template sets";
    case DiscriminatorVariant::expmap_dba:
      return "expmap + DBA, one template";
    case DiscriminatorVariant::expmap_dba_w300:
      return "expmap + DBA, one template, 2.5-s windows, band 5";
    case DiscriminatorVariant::root_motion:
      return ds == eval::Dataset::cmu ? "ours + root motion (speed, vertical velocity)"
                                      : "expmap + DBA, 2.5-s windows, band 5, + root motion";
  }
  return "";
}

}  // namespace

void discriminator_section(Document& doc, const Results& res, const ReportContext& ctx) {
  using eval::Dataset;
  doc.heading("Discriminator with settings given (Section 2, Algorithms 1-3; not nested)");
  doc.paragraph(
      "These configurations were compared on the very splits below, so their figures measure the choice as much as "
      "the method; the nested section above is the honest one. "
      "Mean spatial-temporal templates per style and DOF (Alg. 1), crucial joints (Alg. 2), voting with \"not in the "
      "database\" (Alg. 3, the paper's 9/5·h rule and our calibrated rule), next to an RBF-SVM and 1-NN-DTW run on the "
      "same splits. The paper reports 99.7 % accuracy (Section 2.3) and SVM below 80 % on similar motions (Fig. 7). "
      "Configurations: the paper's (1-s windows, one template per style and DOF); ours (2-s windows, four template "
      "sets per style: k-medoids clusters of the style's windows, each with its own Alg. 1 template); expmap + DBA "
      "(flip-free rotations, DBA templates, 2-s windows, one template per style); on HDM05 also expmap + DBA with "
      "2.5-s windows and band radius 5, the best of the settings measured on these actor splits (so optimistic by "
      "that choice). Clips shorter than a window: crops compared at every shift or whole clips, whichever is "
      "better out of fold (`--short-crop auto`).");
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> cats, sources;
  std::vector<std::vector<double>> bars(4);
  for (const Dataset ds : {Dataset::cmu, Dataset::hdm05})
    for (const DiscriminatorVariant v : discriminator_variants()) {
      const std::string name = discriminator_eval(ds, v);
      const json j = res.get(name);
      if (j.is_null()) continue;
      const bool cmu = ds == Dataset::cmu;
      const std::string label = (cmu ? "CMU, " : "HDM05, ") + describe(ds, v) +
                                (cmu ? " (random splits by trial)" : " (leave one actor out)");
      auto acc = [&](const char* m) {
        return pm(100 * at(j, {m, "accuracy", "mean"}), 100 * at(j, {m, "accuracy", "sd"}));
      };
      rows.push_back({label, acc("discriminator_paper"), acc("discriminator_calibrated"),
                      percent(at(j, {"discriminator_calibrated", "false_reject"})), acc("discriminator_closed_set"),
                      acc("nn_dtw"), acc("svm"),
                      percent(cmu ? at(j, {"discriminator_calibrated", "unknown_reject"})
                                  : at(j, {"open_set", "unknown_reject_calibrated"}))});
      sources.push_back(name);
      cats.push_back((cmu ? "CMU " : "HDM05 ") + std::string(variant_name(v)));
      bars[0].push_back(100 * at(j, {"discriminator_calibrated", "accuracy", "mean"}));
      bars[1].push_back(100 * at(j, {"discriminator_closed_set", "accuracy", "mean"}));
      bars[2].push_back(100 * at(j, {"svm", "accuracy", "mean"}));
      bars[3].push_back(100 * at(j, {"nn_dtw", "accuracy", "mean"}));
    }
  doc.table({"data, features", "paper rule (9/5·h) %", "calibrated %", "known rejected", "closed set %", "1-NN-DTW %",
             "RBF-SVM %", "unknown styles rejected"},
            rows, "Accuracy (mean ± sd over splits; accepted answers count, rejections are errors). Paper: 99.7 %.",
            sources);
  if (!cats.empty()) {
    const std::string png = ctx.dir + "/figures/fig7_baselines.png";
    if (eval::plot_bars(png, cats, {"discriminator (calibrated)", "discriminator (closed set)", "RBF-SVM", "1-NN-DTW"},
                        bars, "Discriminator against the baselines (like the paper's Fig. 7)", "accuracy %"))
      doc.figure(rel(ctx.dir, png), "Fig. 7: recognition accuracy of the discriminator and the baselines");
  }
  // What each HDM05 class is taken for when it is left out of training.
  for (const DiscriminatorVariant v : {DiscriminatorVariant::expmap_dba_w300, DiscriminatorVariant::root_motion}) {
    const std::string name = discriminator_eval(Dataset::hdm05, v);
    const json j = res.get(name);
    if (j.is_null() || !j.contains("open_set")) continue;
    std::vector<std::vector<std::string>> os;
    for (const json& run : j["open_set"].value("runs", json::array())) {
      std::string taken;
      for (const json& t : run.value("taken_for", json::array()))
        taken += (taken.empty() ? "" : ", ") + t[0].get<std::string>() + " " + std::to_string(t[1].get<int>());
      os.push_back({run.value("left_out", ""), run.value("held_out_subject", ""),
                    std::to_string(run.value("unknown_clips", 0)), percent(run.value("unknown_reject_calibrated", 0.0)),
                    percent(run.value("false_reject_calibrated", 0.0)), taken});
    }
    doc.table({"HDM05 class left out (" + std::string(variant_name(v)) + ")", "actor held out", "clips", "rejected",
               "known rejected", "nearest known class"},
              os, "Open set, one class left out of training in turn (calibrated rule).", {name});
  }
  const std::string cmu_paper = discriminator_eval(Dataset::cmu, DiscriminatorVariant::paper);
  const std::string cmu_ours = discriminator_eval(Dataset::cmu, DiscriminatorVariant::ours);
  const json cmu = res.get(cmu_paper);
  for (const auto& [name, label] :
       {std::pair<std::string, std::string>{cmu_paper, "the paper's configuration"}, {cmu_ours, "ours"}}) {
    const json run = res.get(name);
    if (run.is_null()) continue;
    const json loso = run.value("leave_one_subject_out", json());
    if (loso.is_null()) continue;
    auto a = [&](const char* m) {
      return pm(100 * at(loso, {m, "accuracy", "mean"}), 100 * at(loso, {m, "accuracy", "sd"}));
    };
    doc.table({"CMU leave one subject out, " + label, "calibrated %", "closed set %", "1-NN-DTW %", "RBF-SVM %"},
              {{"new performers", a("discriminator_calibrated"), a("discriminator_closed_set"), a("nn_dtw"), a("svm")}},
              "CMU styles are tied to subjects (run only from subject 09), so a held-out subject often has styles no "
              "one else shows.",
              {name});
  }
  if (!cmu.is_null()) {
    std::string ours;
    for (const auto& c : cmu.value("crucial_joints", json::array()))
      ours += (ours.empty() ? "" : ", ") + c.get<std::string>();
    doc.table({"", "crucial joints"},
              {{"paper (Table 2)", kPaperCrucial}, {"ours, CMU", ours}, {"rule", cmu.value("crucial_rule", "")}},
              "Table 2: crucial joints (Alg. 2).", {cmu_paper});
    const std::string templates = ctx.dir + "/" + cmu_paper + "/templates_" + eval::kTemplateFigureBone + ".png";
    if (fs::exists(templates)) doc.figure(rel(ctx.dir, templates), "Fig. 5: mean templates of r-humerus (CMU)");
  }
  for (const DiscriminatorVariant v : {DiscriminatorVariant::paper, DiscriminatorVariant::ours})
    for (const Dataset ds : {Dataset::cmu, Dataset::hdm05}) {
      const std::string png = ctx.dir + "/" + discriminator_eval(ds, v) + "/confusion_discriminator_calibrated.png";
      if (fs::exists(png))
        doc.figure(rel(ctx.dir, png), std::string("Fig. 6: confusion matrix, ") +
                                          (ds == Dataset::cmu ? "CMU" : "HDM05") + " (calibrated rule, " +
                                          (v == DiscriminatorVariant::paper ? "the paper's configuration" : "ours") +
                                          ")");
    }
}

void benchmark_section(Document& doc, const Results& res) {
  const json j = res.get(kBenchmarkCmuMocap);
  if (j.is_null()) return;
  doc.heading("CMU-Mocap prediction benchmark (Li et al. 2018 / Mao et al. 2019 protocol)");
  std::vector<std::vector<std::string>> rows;
  auto row = [&](const std::string& label, const json& v) {
    if (!v.is_array()) return;
    std::vector<std::string> out = {label};
    for (const auto& x : v) out.push_back(cell(num(x), 3));
    rows.push_back(out);
  };
  for (const auto& [action, e] : j["actions"].items()) {
    row(action + " model", e.value("model", json()));
    row(action + " zero-velocity", e.value("zero_velocity", json()));
  }
  row("6-action mean, model", j["mean"].value("model", json()));
  row("6-action mean, zero-velocity", j["mean"].value("zero_velocity", json()));
  if (j.contains("ltd_published_mean")) row("LTD published (8-action mean)", j["ltd_published_mean"]["values"]);
  doc.table({"Euler L2 at", "80 ms", "160 ms", "320 ms", "400 ms", "560 ms", "1000 ms"}, rows,
            "8 samples per action (the reference's starts).", {kBenchmarkCmuMocap});
  if (!j.contains("joint_error_3d")) return;
  const json d = j.value("joint_error_3d", json::object());
  rows.clear();
  auto mm = [&](const std::string& label, const json& v) {
    if (!v.is_array()) return;
    std::vector<std::string> out = {label};
    for (const auto& x : v) out.push_back(x.is_number() ? cell(num(x), 1) : "-");
    rows.push_back(out);
  };
  for (const char* set : {"eight_sample", "whole_test_set"}) {
    const std::string name = std::string(set) == "eight_sample" ? "8 samples" : "whole test set";
    const json m = d.value(set, json::object()).value("mean", json::object());
    mm("6-action mean, " + name + ", model", m.value("model", json()));
    mm("6-action mean, " + name + ", zero-velocity", m.value("zero_velocity", json()));
  }
  const json pub = d.value("published_8_action_means", json::object());
  mm("LTD published, 8 samples (8 actions)", pub.value("ltd_8_sample", json()));
  mm("LTD re-run by PGBIG, whole test set (8 actions)", pub.value("ltd_whole_test_set_rerun_by_pgbig", json()));
  mm("MSR-GCN, whole test set (8 actions)", pub.value("msr_gcn_whole_test_set", json()));
  mm("PGBIG, whole test set (8 actions)", pub.value("pgbig_whole_test_set", json()));
  doc.table({"3D joint error at", "80 ms", "160 ms", "320 ms", "400 ms", "560 ms", "1000 ms"}, rows,
            "Mean joint distance over the 38 joints of LTD's CMU skeleton (its units, the papers' mm), 10 observed "
            "frames; the whole test set is every 35-frame window (stride 1).",
            {kBenchmarkCmuMocap});
}

void write_reproduction_report(const ReportContext& ctx, const Plan& plan) {
  const Results res(plan);
  fs::create_directories(ctx.dir + "/figures");
  Document doc(ctx, plan);
  eval::Report& r = doc.report;
  r.heading("motiongen: reproduction of Liu & Wu 2023, \"Multi-task motion generation\"", 1);
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  r.paragraph(std::string("Mode: ") + mode_name(ctx.config.mode) + "; seed " + std::to_string(ctx.seed) + "; " +
              std::to_string(std::thread::hardware_concurrency()) + " cores; finished " + date + " after " +
              cell(ctx.seconds / 60, 1) + " min. Data: " + ctx.manifest + ".");
  r.code(ctx.command);
  nested_discriminator_section(doc, res, ctx);
  discriminator_section(doc, res, ctx);
  generator_section(doc, res, ctx);
  benchmark_section(doc, res);
  doc.heading("What could not be reproduced, and why");
  std::vector<std::string> notes = ctx.notes;
  notes.push_back(
      "The paper's data (35 actors per movement, 64 samples per style, its \"dataset 2\" classes) is not available: "
      "CMU here has 1-3 subjects per style, so the CMU split is by trial and HDM05 stands in for a second dataset.");
  notes.push_back(
      "Table 4/5's other models (ERD, SRNN, LSTM-3LR, CRBM, FCTSBN, RGP) are quoted from the paper, not re-run; our "
      "baselines are zero-velocity, constant velocity, seed mean and nearest neighbour, computed in the same run.");
  notes.push_back(
      "The paper's normalisation of its MSE is not stated; ours is min-max over the model's training ranges "
      "(non-constant channels), so the paper's numbers are a reference, not a like-for-like comparison.");
  for (const Experiment& e : plan.experiments)
    if (missing(e.job.status))
      notes.push_back("job " + e.job.name + " " + job_status_name(e.job.status) + " (see logs/" + e.job.name + ".log)");
  r.bullets(notes);
  doc.results.bullets(notes);
  r.heading("Jobs and timings");
  std::vector<std::vector<std::string>> rows;
  for (const Experiment& e : plan.experiments) {
    const Job& j = e.job;
    std::string cmd = "motiongen";
    for (const auto& a : j.args) cmd += " " + (a.find(' ') != std::string::npos || a.empty() ? "'" + a + "'" : a);
    rows.push_back(
        {j.name, job_status_name(j.status), j.status == JobStatus::done ? cell(j.seconds, 0) + " s" : "-", cmd});
  }
  r.table({"job", "status", "time", "command"}, rows);
  write_files_atomic({{ctx.dir + "/report.md", r.markdown()},
                      {ctx.dir + "/index.html", r.html("motiongen reproduction report")},
                      {ctx.dir + "/results.md", results_markdown(ctx, plan, res, doc.results)}});
}

}  // namespace motiongen::reproduce
