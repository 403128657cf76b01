// The report's generator section: Table 1, the rollouts against the four
// baselines and the ablations, Tables 4 and 5, Figs. 8-9, transitions, repair.
#include <algorithm>
#include <cmath>

#include "motiongen/eval/plots.h"
#include "reproduce/job_names.h"
#include "reproduce/report_document.h"

namespace motiongen::reproduce {

using eval::cell;
using eval::percent;
using namespace job_names;

namespace {

// The paper's Table 1 (Liu & Wu 2023).
struct PaperTable1Row {
  int layers, units;
  double r2_train, r2_test, mse;
};
constexpr PaperTable1Row kPaperTable1[] = {
    {1, 120, 0.89975, 0.90568, 0.00831}, {1, 240, 0.95624, 0.96245, 0.00327}, {1, 480, 0.99006, 0.55326, 0.00156},
    {2, 120, 0.93654, 0.95248, 0.00529}, {2, 240, 0.99015, 0.99635, 0.00131}, {2, 480, 0.99138, 0.54378, 0.00097},
    {3, 120, 0.95306, 0.96006, 0.00346}, {3, 240, 0.98264, 0.99264, 0.00264}, {3, 480, 0.99325, 0.52136, 0.00083}};

// Rows "method: RMSE deg / MSE" of one eval generator JSON per horizon.
void rollout_table(Document& doc, const Results& res, const std::string& job, const std::string& label,
                   const std::string& caption) {
  const json j = res.get(job);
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
  doc.table(header, rows, caption + " Clips per horizon: " + used + ".", {job});
}

// True when the model is below every baseline at every horizon (RMSE and MSE).
std::string beats_all(const json& j) {
  if (j.is_null()) return "-";
  for (std::size_t i = 0; i < j["horizons"].size(); ++i)
    for (const char* m : {"zero_velocity", "constant_velocity", "seed_mean", "nearest_neighbour"})
      for (const char* e : {"rmse_deg", "mse"}) {
        const double a = num(j["model"][e][i]), b = num(j[m][e][i]);
        if (std::isfinite(a) && std::isfinite(b) && a >= b)
          return std::string("no (") + m + ", h=" + std::to_string(j["horizons"][i].get<int>()) + ")";
      }
  return "yes";
}

using Runs = std::vector<std::pair<std::string, std::string>>;  // job, label

// The recipe with one ingredient switched off: model errors per horizon.
void ablation_table(Document& doc, const Results& res, const Runs& runs, const std::string& what,
                    const std::string& caption) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> sources;
  for (const auto& [name, label] : runs) {
    const json j = res.get(name);
    if (j.is_null()) continue;
    std::vector<std::string> row = {label};
    for (std::size_t i = 0; i < j["horizons"].size(); ++i)
      row.push_back(cell(num(j["model"]["rmse_deg"][i]), 2) + " / " + cell(num(j["model"]["mse"][i]), 4));
    rows.push_back(row);
    sources.push_back(name);
  }
  if (rows.size() > 1) doc.table({what, "h=50 RMSE deg / MSE", "h=100", "h=200"}, rows, caption, sources);
}

void table1(Document& doc, const Results& res, const ReproduceConfig& c) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> sources;
  for (int L : c.grid_layers)
    for (int U : c.grid_units) {
      const json tr = res.get(table1_eval(L, U, false)), te = res.get(table1_eval(L, U, true));
      std::string paper = "-";
      for (const auto& p : kPaperTable1)
        if (p.layers == L && p.units == U)
          paper = cell(p.r2_train, 3) + " / " + cell(p.r2_test, 3) + " / " + cell(p.mse, 5);
      rows.push_back({std::to_string(L) + " x " + std::to_string(U), tr.is_null() ? "-" : cell(num(tr["r2"]), 3),
                      te.is_null() ? "-" : cell(num(te["r2"]), 3),
                      te.is_null() ? "-" : cell(at(te, {"mse", "mean"}), 5), paper});
      for (const bool held_out : {false, true}) sources.push_back(table1_eval(L, U, held_out));
    }
  doc.table({"layers x units", "R² train", "R² test", "MSE test", "paper: R² train / test / MSE"}, rows,
            "Table 1: capacity at an equal time budget (" + cell(c.grid_minutes, 2) +
                " min each, so larger models see fewer epochs): prediction 4 frames (1/30 s) ahead of the true past on "
                "walks, "
                "training trials vs held-out trials "
                "(other trials of subject 35, and subject 02).",
            sources);
}

void table5_and_curves(Document& doc, const Results& res, const ReportContext& ctx) {
  doc.heading("Table 5: reconstruction error (prediction from the true past)", 3);
  doc.paragraph(
      "Every frame of a held-out clip predicted from the true frames up to 4 frames (1/30 s, one step of the residual "
      "recipe's 30 fps model) before it; normalised MSE over the model's training ranges, and RMSE in degrees.");
  std::vector<std::vector<std::string>> t5;
  const std::pair<const char*, std::pair<const char*, const char*>> archs[] = {
      {"residual", {kTable5WalkResidual, kTable5RunResidual}}, {"paper", {kTable5WalkPaper, kTable5RunPaper}}};
  for (const auto& [arch, names] : archs) {
    const json w = res.get(names.first), n = res.get(names.second);
    t5.push_back({std::string("ours, ") + arch, w.is_null() ? "-" : pm(at(w, {"mse", "mean"}), at(w, {"mse", "sd"}), 4),
                  n.is_null() ? "-" : pm(at(n, {"mse", "mean"}), at(n, {"mse", "sd"}), 4),
                  w.is_null() ? "-" : pm(at(w, {"rmse_deg", "mean"}), at(w, {"rmse_deg", "sd"}), 2),
                  n.is_null() ? "-" : pm(at(n, {"rmse_deg", "mean"}), at(n, {"rmse_deg", "sd"}), 2)});
  }
  t5.push_back({"paper, Ours", "0.0225 ± 0.0037", "0.0208 ± 0.0026", "-", "-"});
  t5.push_back({"paper, RGP", "0.0512 ± 0.0050", "0.0485 ± 0.0126", "-", "-"});
  doc.table({"model", "walk MSE", "run MSE", "walk RMSE deg", "run RMSE deg"}, t5,
            "Mean ± sd over held-out clips (walk: 35_01-03, 02_01-02; run: 09_08-09).",
            {kTable5WalkResidual, kTable5RunResidual, kTable5WalkPaper, kTable5RunPaper});
  // Figures 8 and 9.
  auto curve_fig = [&](const std::string& name, const std::string& png, const std::string& title,
                       const std::string& caption) {
    const json j = res.get(name);
    if (j.is_null() || j["per_clip"].empty() || !j["per_clip"][0].contains("curve")) return;
    const json& c0 = j["per_clip"][0];
    const std::vector<float> pred = c0["curve"]["predicted"].get<std::vector<float>>(),
                             act = c0["curve"]["actual"].get<std::vector<float>>();
    const std::string path = ctx.dir + "/figures/" + png;
    if (eval::plot_curves(path, {"actual", "predicted (1/30 s ahead)"}, {act, pred},
                          title + " — " + c0["clip"].get<std::string>(), "degrees"))
      doc.figure(rel(ctx.dir, path), caption);
  };
  curve_fig(kTable5WalkResidual, "fig8_walk_rradius.png", "r-radius pitch, walk",
            "Fig. 8a: predicted vs actual r-radius (rx), walk");
  curve_fig(kTable5RunResidual, "fig8_run_rradius.png", "r-radius pitch, run",
            "Fig. 8b: predicted vs actual r-radius (rx), run");
  curve_fig(kFig9RunLeap, "fig9_run_leap_rhumerus.png", "r-humerus across run -> leap",
            "Fig. 9: r-humerus (rx) across a run -> leap transition (CMU 49_04), run model");
}

void transitions_and_repair(Document& doc, const Results& res) {
  doc.heading("Style transitions", 3);
  std::vector<std::vector<std::string>> tr;
  std::vector<std::string> sources;
  for (const char* n : {kTransitionsWalkRun, kTransitionsRunWalk}) {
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
                  percent(num(j["seams_within_real_range"]), 0), cell(naive, 2),
                  percent(num(j["naive_cut_within_real_range"]), 0)});
    sources.push_back(n);
  }
  doc.table({"transition", "seeds", "real 99th pct (deg/frame)", "worst seam peak", "seams within", "worst naive cut",
             "naive cuts within"},
            tr,
            "Peak pose speed (L2 over the rotational DOF of the frame-to-frame change, within ±4 frames of each seam) "
            "against the "
            "99th percentile inside real clips of those styles. Naive cut: the seed followed directly by a real clip "
            "of the last style.",
            sources);
  doc.heading("Repair of missing joints", 3);
  const json rp = res.get(kRepairWalk);
  if (!rp.is_null()) {
    std::vector<std::vector<std::string>> rr;
    for (const auto& cl : rp["cells"])
      rr.push_back({std::to_string(cl["gap"].get<int>()), std::to_string(cl["joints"].get<int>()),
                    std::to_string(cl["cases"].get<int>()), cell(num(cl["model"]), 2), cell(num(cl["linear"]), 2),
                    cell(num(cl["cubic"]), 2)});
    doc.table({"gap (frames)", "joints", "cases", "model RMSE deg", "linear", "cubic spline"}, rr,
              "Held-out walks, random gaps and bones; goal: below linear for gaps >= 30 frames.", {kRepairWalk});
  }
}

}  // namespace

void generator_section(Document& doc, const Results& res, const ReportContext& ctx) {
  const ReproduceConfig& c = ctx.config;
  doc.heading("Generator (Section 3, 4.2-4.3)");
  doc.paragraph(
      "Every model trained under a time budget of " + cell(c.model_minutes, 2) +
      " min (Table 1: " + cell(c.grid_minutes, 2) + " min), one torch thread, seed " + std::to_string(ctx.seed) +
      " (and " + std::to_string(ctx.seed + 1) +
      " for the second-seed runs). `residual` is our default recipe; `paper` the paper's architecture. The styles "
      "trained from a few long takes (slow walk, uneven terrain) also train on copies played at 0.8x and 1.25x and "
      "mirrored left for right (`--tempo 0.8,1,1.25 --mirror 1`).");
  table1(doc, res, c);
  // Goal runs.
  doc.heading("Held-out walks and slow walks against the four baselines", 3);
  const std::string seed1 = std::to_string(ctx.seed), seed2 = std::to_string(ctx.seed + 1);
  std::vector<std::vector<std::string>> goal;
  std::vector<std::string> sources;
  for (const auto& [name, label] : Runs{{kGoalWalkResidual, "walk, residual, seed " + seed1},
                                        {kGoalWalkResidualSeed2, "walk, residual, seed " + seed2},
                                        {kGoalWalkPaper, "walk, paper"},
                                        {kGoalSlowResidual, "slow walk, residual, seed " + seed1},
                                        {kGoalSlowResidualSeed2, "slow walk, residual, seed " + seed2},
                                        {kGoalSlowPaper, "slow walk, paper"}}) {
    goal.push_back({label, beats_all(res.get(name))});
    sources.push_back(name);
  }
  doc.table({"run", "below all four baselines at every horizon?"}, goal,
            "Goal: below zero-velocity, constant velocity, seed mean and nearest neighbour, with two training seeds.",
            sources);
  rollout_table(doc, res, kGoalWalkResidual, "walk (residual)",
                "Held-out walks (35_01-03, subject 02), seed 120 frames.");
  rollout_table(doc, res, kGoalWalkPaper, "walk (paper)", "The same clips, the paper's architecture.");
  rollout_table(doc, res, kGoalSlowResidual, "slow walk (residual)",
                "Slow walks of subjects 07 and 08 (model: long takes of 91, 104).");
  ablation_table(doc, res,
                 {{kGoalWalkResidual, "residual recipe (all on)"},
                  {ablation_eval(WalkAblation::no_rollout), "without the rollout loss (1 step)"},
                  {ablation_eval(WalkAblation::full_rate), "at 120 fps (no 30 fps model)"},
                  {ablation_eval(WalkAblation::absolute), "absolute inputs (not relative to the window mean)"},
                  {ablation_eval(WalkAblation::no_clipping), "without gradient clipping"},
                  {ablation_eval(WalkAblation::world_root), "world-frame root (AMC root angles, world velocity)"},
                  {kGoalWalkPaper, "paper architecture"}},
                 "walk model",
                 "What each ingredient is worth: the residual recipe with one switched off, same budget and seed, "
                 "held-out walks.");
  ablation_table(
      doc, res,
      {{kGoalSlowResidual, "slow-walk recipe (residual + tempo and mirrored copies, 120-frame window, lr 3e-4)"},
       {ablation_eval(SlowWalkAblation::world_root), "world-frame root (AMC root angles, world velocity)"},
       {ablation_eval(SlowWalkAblation::no_tempo), "without the tempo copies"},
       {ablation_eval(SlowWalkAblation::no_mirror), "without the mirrored copies"},
       {ablation_eval(SlowWalkAblation::short_window), "the walk's 60-frame window and lr 1e-3"},
       {kGoalSlowPaper, "paper architecture"}},
      "slow-walk model",
      "The ingredients aimed at new performers, on the slow walks of subjects 07 and 08: the recipe with one switched "
      "off.");
  // Table 4.
  doc.heading("Table 4: prediction error at 100/200/400 frames (long takes split in time)", 3);
  doc.paragraph(
      "The long takes 91_10, 91_27, 104_35 (slow walk) and 03_03, 03_04 (uneven terrain) split in time: the first 70 % "
      "trains, the last 30 % tests, 240 frames between them. This is the one place where a trial is on both sides. "
      "Paper (\"Ours\", normalised MSE): 0.0033 / 0.0058 / 0.0091 at 100 / 200 / 400 frames; ERD 0.0093 / 0.0125 / "
      "0.0178.");
  rollout_table(doc, res, kTable4SlowResidual, "slow walk (residual)", "Table 4, slow walk, seed 240 frames.");
  rollout_table(doc, res, kTable4SlowPaper, "slow walk (paper)", "Table 4, slow walk, the paper's architecture.");
  rollout_table(doc, res, kTable4UnevenResidual, "uneven terrain (residual)", "Table 4, uneven-terrain walk.");
  rollout_table(doc, res, kTable4UnevenPaper, "uneven terrain (paper)",
                "Table 4, uneven-terrain walk, the paper's architecture.");
  table5_and_curves(doc, res, ctx);
  transitions_and_repair(doc, res);
}

}  // namespace motiongen::reproduce
