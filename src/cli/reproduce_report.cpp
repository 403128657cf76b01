// The reproduction report: every table from the jobs' own JSON outputs (so it
// carries exactly the numbers the evaluation commands print), next to the
// paper's numbers, with figures drawn by gnuplot.
#include <cmath>
#include <ctime>
#include <map>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/reproduce.h"
#include "eval/plots.h"
#include "eval/report.h"
#include "mocap/error.h"
#include "mocap/io.h"

namespace motiongen::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using eval::cell;
using eval::percent;

// The paper's numbers (Liu & Wu 2023).
struct PaperTable1Row {
  int layers, units;
  double r2_train, r2_test, mse;
};
constexpr PaperTable1Row kPaperTable1[] = {
    {1, 120, 0.89975, 0.90568, 0.00831}, {1, 240, 0.95624, 0.96245, 0.00327}, {1, 480, 0.99006, 0.55326, 0.00156},
    {2, 120, 0.93654, 0.95248, 0.00529}, {2, 240, 0.99015, 0.99635, 0.00131}, {2, 480, 0.99138, 0.54378, 0.00097},
    {3, 120, 0.95306, 0.96006, 0.00346}, {3, 240, 0.98264, 0.99264, 0.00264}, {3, 480, 0.99325, 0.52136, 0.00083}};
const char* const kPaperCrucial = "root, lfemur, ltibia, lfoot, rfemur, rtibia, rfoot, lowerback, upperback, thorax, lowerneck, "
                                  "upperneck, head, lhumerus, lradius, rhumerus, rradius";

// The JSON each job wrote (its stdout file, or summary.json of its folder),
// read once; null for a job that is missing, failed or wrote no JSON.
class Results {
 public:
  explicit Results(const std::vector<Job>& jobs) {
    for (const Job& j : jobs) {
      if (j.status != "done" && j.status != "reused") continue;
      try {
        parsed_[j.name] = json::parse(read_file(!j.stdout_file.empty() ? j.stdout_file : j.creates));
      } catch (const std::exception&) {
      }
    }
  }
  json get(const std::string& name) const {
    const auto it = parsed_.find(name);
    return it == parsed_.end() ? json(nullptr) : it->second;
  }

 private:
  std::map<std::string, json> parsed_;
};

double num(const json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }
double at(const json& j, std::initializer_list<const char*> path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return std::nan("");
    p = &(*p)[k];
  }
  return num(*p);
}
std::string pm(double m, double sd, int d = 1) { return std::isfinite(m) ? cell(m, d) + " ± " + cell(sd, d) : "-"; }
std::string rel(const std::string& dir, const std::string& path) { return fs::relative(path, dir).generic_string(); }

void discriminator_section(eval::Report& r, const Results& res, const ReproduceContext& ctx) {
  r.heading("Discriminator (Section 2, Algorithms 1-3)");
  r.paragraph("Mean spatial-temporal templates per style and DOF (Alg. 1), crucial joints (Alg. 2), voting with \"not in the "
              "database\" (Alg. 3, the paper's 9/5·h rule and our calibrated rule), next to an RBF-SVM and 1-NN-DTW run on the "
              "same splits. The paper reports 99.7 % accuracy (Section 2.3) and SVM below 80 % on similar motions (Fig. 7). "
              "Configurations: the paper's (1-s windows, one template per style and DOF); ours (2-s windows, four template "
              "sets per style: k-medoids clusters of the style's windows, each with its own Alg. 1 template); expmap + DBA "
              "(flip-free rotations, DBA templates, 2-s windows, one template per style); on HDM05 also expmap + DBA with "
              "2.5-s windows and band radius 5, the best of the settings measured on these actor splits (so optimistic by "
              "that choice). Clips shorter than a window: crops compared at every shift or whole clips, whichever is "
              "better out of fold (`--short-crop auto`).");
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> cats;
  std::vector<std::vector<double>> bars(4);
  for (const std::string ds : {"cmu", "hdm05"})
    for (const std::string v : {"paper", "default", "expmap-dba", "expmap-dba-w300", "root-motion"}) {
      const json j = res.get("disc-" + ds + "-" + v);
      if (j.is_null()) continue;
      const std::string what = v == "paper"             ? "the paper's: Euler + Alg. 1, one template"
                               : v == "default"         ? "ours: Euler + Alg. 1, 4 template sets"
                               : v == "expmap-dba"      ? "expmap + DBA, one template"
                               : v == "expmap-dba-w300" ? "expmap + DBA, one template, 2.5-s windows, band 5"
                               : ds == "cmu"            ? "ours + root motion (speed, vertical velocity)"
                                                        : "expmap + DBA, 2.5-s windows, band 5, + root motion";
      const std::string label = (ds == "cmu" ? "CMU, " : "HDM05, ") + what +
                                (ds == "cmu" ? " (random splits by trial)" : " (leave one actor out)");
      auto acc = [&](const char* m) { return pm(100 * at(j, {m, "accuracy", "mean"}), 100 * at(j, {m, "accuracy", "sd"})); };
      rows.push_back({label, acc("discriminator_paper"), acc("discriminator_calibrated"),
                      percent(at(j, {"discriminator_calibrated", "false_reject"})), acc("discriminator_closed_set"), acc("nn_dtw"),
                      acc("svm"),
                      percent(ds == "cmu" ? at(j, {"discriminator_calibrated", "unknown_reject"})
                                          : at(j, {"open_set", "unknown_reject_calibrated"}))});
      cats.push_back((ds == "cmu" ? "CMU " : "HDM05 ") + std::string(v));
      bars[0].push_back(100 * at(j, {"discriminator_calibrated", "accuracy", "mean"}));
      bars[1].push_back(100 * at(j, {"discriminator_closed_set", "accuracy", "mean"}));
      bars[2].push_back(100 * at(j, {"svm", "accuracy", "mean"}));
      bars[3].push_back(100 * at(j, {"nn_dtw", "accuracy", "mean"}));
    }
  r.table({"data, features", "paper rule (9/5·h) %", "calibrated %", "known rejected", "closed set %", "1-NN-DTW %", "RBF-SVM %",
           "unknown styles rejected"},
          rows, "Accuracy (mean ± sd over splits; accepted answers count, rejections are errors). Paper: 99.7 %.");
  if (!cats.empty()) {
    const std::string png = ctx.dir + "/figures/fig7_baselines.png";
    if (eval::plot_bars(png, cats, {"discriminator (calibrated)", "discriminator (closed set)", "RBF-SVM", "1-NN-DTW"}, bars,
                        "Discriminator against the baselines (like the paper's Fig. 7)", "accuracy %"))
      r.figure(rel(ctx.dir, png), "Fig. 7: recognition accuracy of the discriminator and the baselines");
  }
  // What each HDM05 class is taken for when it is left out of training.
  for (const std::string v : {"expmap-dba-w300", "root-motion"}) {
    const json j = res.get("disc-hdm05-" + v);
    if (j.is_null() || !j.contains("open_set")) continue;
    std::vector<std::vector<std::string>> os;
    for (const json& run : j["open_set"].value("runs", json::array())) {
      std::string taken;
      for (const json& t : run.value("taken_for", json::array()))
        taken += (taken.empty() ? "" : ", ") + t[0].get<std::string>() + " " + std::to_string(t[1].get<int>());
      os.push_back({run.value("left_out", ""), run.value("held_out_subject", ""), std::to_string(run.value("unknown_clips", 0)),
                    percent(run.value("unknown_reject_calibrated", 0.0)), percent(run.value("false_reject_calibrated", 0.0)),
                    taken});
    }
    r.table({"HDM05 class left out (" + v + ")", "actor held out", "clips", "rejected", "known rejected", "nearest known class"},
            os, "Open set, one class left out of training in turn (calibrated rule).");
  }
  const json cmu = res.get("disc-cmu-paper");
  const json cmu_ours = res.get("disc-cmu-default");
  for (const auto& [name, run] : {std::pair<std::string, json>{"the paper's configuration", cmu}, {"ours", cmu_ours}}) {
    if (run.is_null()) continue;
    const json loso = run.value("leave_one_subject_out", json());
    if (loso.is_null()) continue;
    auto a = [&](const char* m) { return pm(100 * at(loso, {m, "accuracy", "mean"}), 100 * at(loso, {m, "accuracy", "sd"})); };
    r.table({"CMU leave one subject out, " + name, "calibrated %", "closed set %", "1-NN-DTW %", "RBF-SVM %"},
            {{"new performers", a("discriminator_calibrated"), a("discriminator_closed_set"), a("nn_dtw"), a("svm")}},
            "CMU styles are tied to subjects (run only from subject 09), so a held-out subject often has styles no one else shows.");
  }
  if (!cmu.is_null()) {
    std::string ours;
    for (const auto& c : cmu.value("crucial_joints", json::array())) ours += (ours.empty() ? "" : ", ") + c.get<std::string>();
    r.table({"", "crucial joints"}, {{"paper (Table 2)", kPaperCrucial}, {"ours, CMU", ours}, {"rule", cmu.value("crucial_rule", "")}},
            "Table 2: crucial joints (Alg. 2).");
    const std::string dir = ctx.dir + "/disc-cmu-paper/";
    if (fs::exists(dir + "templates_rhumerus.png"))
      r.figure(rel(ctx.dir, dir + "templates_rhumerus.png"), "Fig. 5: mean templates of r-humerus (CMU)");
  }
  for (const std::string v : {"paper", "default"})
    for (const std::string ds : {"cmu", "hdm05"}) {
      const std::string png = ctx.dir + "/disc-" + ds + "-" + v + "/confusion_discriminator_calibrated.png";
      if (fs::exists(png))
        r.figure(rel(ctx.dir, png), std::string("Fig. 6: confusion matrix, ") + (ds == "cmu" ? "CMU" : "HDM05") +
                                        " (calibrated rule, " + (v == "paper" ? "the paper's configuration" : "ours") + ")");
    }
}

// Rows "method: RMSE deg / MSE" of one eval generator JSON per horizon.
void rollout_table(eval::Report& r, const json& j, const std::string& label, const std::string& caption) {
  if (j.is_null()) return;
  std::vector<std::string> header = {label};
  for (const auto& h : j["horizons"]) header.push_back("h=" + std::to_string(h.get<int>()) + " RMSE deg / MSE");
  std::vector<std::vector<std::string>> rows;
  for (const char* m : {"model", "zero_velocity", "constant_velocity", "seed_mean", "nearest_neighbour"}) {
    std::vector<std::string> row = {m};
    for (std::size_t i = 0; i < j["horizons"].size(); ++i)
      row.push_back(cell(num(j[m]["rmse_deg"][i]), 2) + " / " + cell(num(j[m]["mse"][i]), 4));
    rows.push_back(row);
  }
  std::string used;
  for (const auto& n : j["clips_used"]) used += (used.empty() ? "" : ", ") + std::to_string(n.get<int>());
  r.table(header, rows, caption + " Clips per horizon: " + used + ".");
}

// True when the model is below every baseline at every horizon (RMSE and MSE).
std::string beats_all(const json& j) {
  if (j.is_null()) return "-";
  for (std::size_t i = 0; i < j["horizons"].size(); ++i)
    for (const char* m : {"zero_velocity", "constant_velocity", "seed_mean", "nearest_neighbour"})
      for (const char* e : {"rmse_deg", "mse"}) {
        const double a = num(j["model"][e][i]), b = num(j[m][e][i]);
        if (std::isfinite(a) && std::isfinite(b) && a >= b) return std::string("no (") + m + ", h=" + std::to_string(j["horizons"][i].get<int>()) + ")";
      }
  return "yes";
}

void generator_section(eval::Report& r, const Results& res, const ReproduceContext& ctx) {
  const ReproduceConfig& c = ctx.config;
  r.heading("Generator (Section 3, 4.2-4.3)");
  r.paragraph("Every model trained under a time budget of " + cell(c.model_minutes, 2) + " min (Table 1: " + cell(c.grid_minutes, 2) +
              " min), one torch thread, seed " + std::to_string(ctx.seed) + " (and " + std::to_string(ctx.seed + 1) +
              " for the second-seed runs). `residual` is our default recipe; `paper` the paper's architecture. The styles "
              "trained from a few long takes (slow walk, uneven terrain) also train on copies played at 0.8x and 1.25x and "
              "mirrored left for right (`--tempo 0.8,1,1.25 --mirror 1`).");
  // Table 1.
  std::vector<std::vector<std::string>> rows;
  for (int L : c.grid_layers)
    for (int U : c.grid_units) {
      const std::string tag = std::to_string(L) + "x" + std::to_string(U);
      const json tr = res.get("table1-" + tag + "-train"), te = res.get("table1-" + tag + "-test");
      std::string paper = "-";
      for (const auto& p : kPaperTable1)
        if (p.layers == L && p.units == U) paper = cell(p.r2_train, 3) + " / " + cell(p.r2_test, 3) + " / " + cell(p.mse, 5);
      rows.push_back({std::to_string(L) + " x " + std::to_string(U), tr.is_null() ? "-" : cell(num(tr["r2"]), 3),
                      te.is_null() ? "-" : cell(num(te["r2"]), 3), te.is_null() ? "-" : cell(at(te, {"mse", "mean"}), 5), paper});
    }
  r.table({"layers x units", "R² train", "R² test", "MSE test", "paper: R² train / test / MSE"}, rows,
          "Table 1: capacity at an equal time budget (" + cell(c.grid_minutes, 2) +
              " min each, so larger models see fewer epochs): prediction 4 frames (1/30 s) ahead of the true past on walks, "
              "training trials vs held-out trials "
              "(other trials of subject 35, and subject 02).");
  // Goal runs.
  r.heading("Held-out walks and slow walks against the four baselines", 3);
  const std::string seed1 = std::to_string(ctx.seed), seed2 = std::to_string(ctx.seed + 1);
  std::vector<std::vector<std::string>> goal;
  for (const auto& [name, label] : std::vector<std::pair<std::string, std::string>>{
           {"goal-walk-residual", "walk, residual, seed " + seed1}, {"goal-walk-residual-seed2", "walk, residual, seed " + seed2},
           {"goal-walk-paper", "walk, paper"}, {"goal-slow-residual", "slow walk, residual, seed " + seed1},
           {"goal-slow-residual-seed2", "slow walk, residual, seed " + seed2}, {"goal-slow-paper", "slow walk, paper"}})
    goal.push_back({label, beats_all(res.get(name))});
  r.table({"run", "below all four baselines at every horizon?"}, goal,
          "Goal: below zero-velocity, constant velocity, seed mean and nearest neighbour, with two training seeds.");
  rollout_table(r, res.get("goal-walk-residual"), "walk (residual)", "Held-out walks (35_01-03, subject 02), seed 120 frames.");
  rollout_table(r, res.get("goal-walk-paper"), "walk (paper)", "The same clips, the paper's architecture.");
  rollout_table(r, res.get("goal-slow-residual"), "slow walk (residual)", "Slow walks of subjects 07 and 08 (model: long takes of 91, 104).");
  // Ablation: the recipe with one ingredient switched off, model errors per horizon.
  const auto ablation = [&](const std::vector<std::pair<std::string, std::string>>& runs, const std::string& what,
                            const std::string& caption) {
    std::vector<std::vector<std::string>> ab;
    for (const auto& [name, label] : runs) {
      const json j = res.get(name);
      if (j.is_null()) continue;
      std::vector<std::string> row = {label};
      for (std::size_t i = 0; i < j["horizons"].size(); ++i)
        row.push_back(cell(num(j["model"]["rmse_deg"][i]), 2) + " / " + cell(num(j["model"]["mse"][i]), 4));
      ab.push_back(row);
    }
    if (ab.size() > 1) r.table({what, "h=50 RMSE deg / MSE", "h=100", "h=200"}, ab, caption);
  };
  ablation({{"goal-walk-residual", "residual recipe (all on)"}, {"goal-walk-no-rollout", "without the rollout loss (1 step)"},
            {"goal-walk-full-rate", "at 120 fps (no 30 fps model)"}, {"goal-walk-absolute", "absolute inputs (not relative to the window mean)"},
            {"goal-walk-no-clipping", "without gradient clipping"},
            {"goal-walk-world-root", "world-frame root (AMC root angles, world velocity)"}, {"goal-walk-paper", "paper architecture"}},
           "walk model", "What each ingredient is worth: the residual recipe with one switched off, same budget and seed, held-out walks.");
  ablation({{"goal-slow-residual", "slow-walk recipe (residual + tempo and mirrored copies, 120-frame window, lr 3e-4)"},
            {"goal-slow-world-root", "world-frame root (AMC root angles, world velocity)"},
            {"goal-slow-no-tempo", "without the tempo copies"}, {"goal-slow-no-mirror", "without the mirrored copies"},
            {"goal-slow-short-window", "the walk's 60-frame window and lr 1e-3"},
            {"goal-slow-paper", "paper architecture"}},
           "slow-walk model", "The ingredients aimed at new performers, on the slow walks of subjects 07 and 08: the recipe with one switched off.");
  // Table 4.
  r.heading("Table 4: prediction error at 100/200/400 frames (long takes split in time)", 3);
  r.paragraph("The long takes 91_10, 91_27, 104_35 (slow walk) and 03_03, 03_04 (uneven terrain) split in time: the first 70 % "
              "trains, the last 30 % tests, 240 frames between them. This is the one place where a trial is on both sides. "
              "Paper (\"Ours\", normalised MSE): 0.0033 / 0.0058 / 0.0091 at 100 / 200 / 400 frames; ERD 0.0093 / 0.0125 / 0.0178.");
  rollout_table(r, res.get("table4-slow-residual"), "slow walk (residual)", "Table 4, slow walk, seed 240 frames.");
  rollout_table(r, res.get("table4-slow-paper"), "slow walk (paper)", "Table 4, slow walk, the paper's architecture.");
  rollout_table(r, res.get("table4-uneven-residual"), "uneven terrain (residual)", "Table 4, uneven-terrain walk.");
  rollout_table(r, res.get("table4-uneven-paper"), "uneven terrain (paper)", "Table 4, uneven-terrain walk, the paper's architecture.");
  // Table 5.
  r.heading("Table 5: reconstruction error (prediction from the true past)", 3);
  r.paragraph("Every frame of a held-out clip predicted from the true frames up to 4 frames (1/30 s, one step of the residual "
              "recipe's 30 fps model) before it; normalised MSE over the model's training ranges, and RMSE in degrees.");
  std::vector<std::vector<std::string>> t5;
  for (const char* arch : {"residual", "paper"}) {
    const json w = res.get(std::string("table5-walk-") + arch), n = res.get(std::string("table5-run-") + arch);
    t5.push_back({std::string("ours, ") + arch, w.is_null() ? "-" : pm(at(w, {"mse", "mean"}), at(w, {"mse", "sd"}), 4),
                  n.is_null() ? "-" : pm(at(n, {"mse", "mean"}), at(n, {"mse", "sd"}), 4),
                  w.is_null() ? "-" : pm(at(w, {"rmse_deg", "mean"}), at(w, {"rmse_deg", "sd"}), 2),
                  n.is_null() ? "-" : pm(at(n, {"rmse_deg", "mean"}), at(n, {"rmse_deg", "sd"}), 2)});
  }
  t5.push_back({"paper, Ours", "0.0225 ± 0.0037", "0.0208 ± 0.0026", "-", "-"});
  t5.push_back({"paper, RGP", "0.0512 ± 0.0050", "0.0485 ± 0.0126", "-", "-"});
  r.table({"model", "walk MSE", "run MSE", "walk RMSE deg", "run RMSE deg"}, t5,
          "Mean ± sd over held-out clips (walk: 35_01-03, 02_01-02; run: 09_08-09).");
  // Figures 8 and 9.
  auto curve_fig = [&](const std::string& name, const std::string& png, const std::string& title, const std::string& caption) {
    const json j = res.get(name);
    if (j.is_null() || j["per_clip"].empty() || !j["per_clip"][0].contains("curve")) return;
    const json& c0 = j["per_clip"][0];
    const std::vector<float> pred = c0["curve"]["predicted"].get<std::vector<float>>(), act = c0["curve"]["actual"].get<std::vector<float>>();
    const std::string path = ctx.dir + "/figures/" + png;
    if (eval::plot_curves(path, {"actual", "predicted (1/30 s ahead)"}, {act, pred}, title + " — " + c0["clip"].get<std::string>(), "degrees"))
      r.figure(rel(ctx.dir, path), caption);
  };
  curve_fig("table5-walk-residual", "fig8_walk_rradius.png", "r-radius pitch, walk", "Fig. 8a: predicted vs actual r-radius (rx), walk");
  curve_fig("table5-run-residual", "fig8_run_rradius.png", "r-radius pitch, run", "Fig. 8b: predicted vs actual r-radius (rx), run");
  curve_fig("fig9-run-leap", "fig9_run_leap_rhumerus.png", "r-humerus across run -> leap", "Fig. 9: r-humerus (rx) across a run -> leap transition (CMU 49_04), run model");
  // Transitions.
  r.heading("Style transitions", 3);
  std::vector<std::vector<std::string>> tr;
  for (const char* n : {"transitions-walk-run", "transitions-run-walk"}) {
    const json j = res.get(n);
    if (j.is_null()) continue;
    double worst = 0, naive = 0;
    for (const auto& cs : j["cases"]) {
      for (const auto& p : cs["seam_peaks"]) worst = std::max(worst, num(p));
      if (cs["naive_peak"].is_number()) naive = std::max(naive, num(cs["naive_peak"]));
    }
    std::string styles;
    for (const auto& s : j["styles"]) styles += (styles.empty() ? "" : " -> ") + s.get<std::string>();
    tr.push_back({styles, std::to_string(j["cases"].size()), cell(num(j["real_p99_deg_per_frame"]), 2), cell(worst, 2),
                  percent(num(j["seams_within_real_range"]), 0), cell(naive, 2), percent(num(j["naive_cut_within_real_range"]), 0)});
  }
  r.table({"transition", "seeds", "real 99th pct (deg/frame)", "worst seam peak", "seams within", "worst naive cut", "naive cuts within"}, tr,
          "Peak pose speed (L2 over the rotational DOF of the frame-to-frame change, within ±4 frames of each seam) against the "
          "99th percentile inside real clips of those styles. Naive cut: the seed followed directly by a real clip of the last style.");
  // Repair.
  r.heading("Repair of missing joints", 3);
  const json rp = res.get("repair-walk");
  if (!rp.is_null()) {
    std::vector<std::vector<std::string>> rr;
    for (const auto& cl : rp["cells"])
      rr.push_back({std::to_string(cl["gap"].get<int>()), std::to_string(cl["joints"].get<int>()), std::to_string(cl["cases"].get<int>()),
                    cell(num(cl["model"]), 2), cell(num(cl["linear"]), 2), cell(num(cl["cubic"]), 2)});
    r.table({"gap (frames)", "joints", "cases", "model RMSE deg", "linear", "cubic spline"}, rr,
            "Held-out walks, random gaps and bones; goal: below linear for gaps >= 30 frames.");
  }
}

void benchmark_section(eval::Report& r, const Results& res) {
  const json j = res.get("benchmark-cmu-mocap");
  if (j.is_null()) return;
  r.heading("CMU-Mocap prediction benchmark (Li et al. 2018 / Mao et al. 2019 protocol)");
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
  r.table({"Euler L2 at", "80 ms", "160 ms", "320 ms", "400 ms", "560 ms", "1000 ms"}, rows, "8 samples per action (the reference's starts).");
}

}  // namespace

void write_reproduction_report(const ReproduceContext& ctx, const std::vector<Job>& jobs) {
  const Results res(jobs);
  fs::create_directories(ctx.dir + "/figures");
  eval::Report r;
  r.heading("motiongen: reproduction of Liu & Wu 2023, \"Multi-task motion generation\"", 1);
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  r.paragraph("Mode: " + ctx.config.mode + "; seed " + std::to_string(ctx.seed) + "; " + std::to_string(std::thread::hardware_concurrency()) +
              " cores; finished " + date + " after " + cell(ctx.seconds / 60, 1) + " min. Data: " + ctx.manifest + ".");
  r.code(ctx.command);
  discriminator_section(r, res, ctx);
  generator_section(r, res, ctx);
  benchmark_section(r, res);
  r.heading("What could not be reproduced, and why");
  std::vector<std::string> notes = ctx.notes;
  notes.push_back("The paper's data (35 actors per movement, 64 samples per style, its \"dataset 2\" classes) is not available: "
                  "CMU here has 1-3 subjects per style, so the CMU split is by trial and HDM05 stands in for a second dataset.");
  notes.push_back("Table 4/5's other models (ERD, SRNN, LSTM-3LR, CRBM, FCTSBN, RGP) are quoted from the paper, not re-run; our "
                  "baselines are zero-velocity, constant velocity, seed mean and nearest neighbour, computed in the same run.");
  notes.push_back("The paper's normalisation of its MSE is not stated; ours is min-max over the model's training ranges "
                  "(non-constant channels), so the paper's numbers are a reference, not a like-for-like comparison.");
  for (const Job& j : jobs)
    if (j.status == "failed" || j.status == "skipped") notes.push_back("job " + j.name + " " + j.status + " (see logs/" + j.name + ".log)");
  r.bullets(notes);
  r.heading("Jobs and timings");
  std::vector<std::vector<std::string>> rows;
  for (const Job& j : jobs) {
    std::string cmd = "motiongen";
    for (const auto& a : j.args) cmd += " " + (a.find(' ') != std::string::npos || a.empty() ? "'" + a + "'" : a);
    rows.push_back({j.name, j.status, j.status == "done" ? cell(j.seconds, 0) + " s" : "-", cmd});
  }
  r.table({"job", "status", "time", "command"}, rows);
  write_files_atomic({{ctx.dir + "/report.md", r.markdown()}, {ctx.dir + "/index.html", r.html("motiongen reproduction report")}});
}

}  // namespace motiongen::cli
