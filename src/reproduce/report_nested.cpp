// The report's nested discriminator section: every method side by side in
// the nested protocol (settings and method chosen inside each outer training
// split), read from the nested evaluations' summary.json.
#include <algorithm>
#include <cmath>

#include "reproduce/job_names.h"
#include "reproduce/report_document.h"

namespace motiongen::reproduce {

using eval::percent;
using namespace job_names;

namespace {

std::string pct(const json& o, const char* key) { return percent(at(o, {key})); }

// One row per method of a nested report.
std::vector<std::vector<std::string>> method_rows(const json& nested, bool open_set_per_method) {
  std::vector<std::vector<std::string>> rows;
  for (const json& m : nested.value("methods", json::array())) {
    std::vector<std::string> seen;
    std::string chosen;
    for (const json& c : m.value("chosen_per_split", json::array())) {
      if (!c.is_string() || std::find(seen.begin(), seen.end(), c.get<std::string>()) != seen.end()) continue;
      seen.push_back(c.get<std::string>());
      chosen += (chosen.empty() ? "" : "; ") + seen.back();
    }
    std::vector<std::string> row{m.value("method", std::string("?")),
                                 pm(100 * at(m, {"accuracy_mean"}), 100 * at(m, {"accuracy_sd"})),
                                 pct(m, "accuracy_pooled"), pct(m, "closed_set_mean"), pct(m, "known_rejected_mean")};
    if (open_set_per_method) {
      row.push_back(m.contains("unknown_rejected_mean") ? pct(m, "unknown_rejected_mean") : "-");
      row.push_back(m.contains("auroc_mean") ? eval::cell(at(m, {"auroc_mean"}), 3) : "-");
    }
    row.push_back(chosen.empty() ? "-" : chosen);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

void nested_discriminator_section(Document& doc, const Results& res, const ReportContext& ctx) {
  using eval::Dataset;
  const json cmu = res.get(discriminator_nested_eval(Dataset::cmu));
  const json hdm = res.get(discriminator_nested_eval(Dataset::hdm05));
  if (cmu.is_null() && hdm.is_null()) return;
  doc.heading("Discriminator, nested (settings and method chosen inside each training split)");
  doc.paragraph(
      "Every setting the grid varies and the method itself (the paper's Alg. 1-3, the template voter, k-NN DTW over "
      "all DOF, MiniRocket with a ridge classifier, an ensemble) are chosen by an inner cross-validation on each outer "
      "split's training clips alone; the outer test clips are scored once. Each kind's own inner winner is scored "
      "the same way beside the overall choice (`auto`), and the RBF-SVM on the same splits. Rejection: per-style "
      "limits on each method's score from out-of-fold training clips. Grid: `" +
      ctx.config.disc_grid +
      "` (docs/recognition.md). Accepted and right: a rejected known clip counts as an error; closed set: the "
      "named style alone.");
  const std::vector<std::string> head{"method", "accepted and right %", "pooled", "closed set", "known rejected"};
  if (!hdm.is_null() && hdm.contains("nested")) {
    const json& n = hdm["nested"];
    std::vector<std::string> h = head;
    h.push_back("chosen");
    doc.table(h, method_rows(n, false), "HDM05, leave one actor out (mean ± sd over the 4 actors; pooled over clips).",
              {discriminator_nested_eval(Dataset::hdm05)});
    if (n.contains("open_set")) {
      const json& o = n["open_set"];
      doc.table({"HDM05 open set (auto)", "unknown rejected", "known rejected", "AUROC (mean)", "AUROC (pooled)",
                 "unknown rejected at 5 % known"},
                {{"one class left out in turn", pct(o, "unknown_rejected_mean"), pct(o, "known_rejected_mean"),
                  eval::cell(at(o, {"auroc_mean"}), 3), eval::cell(at(o, {"auroc_pooled"}), 3),
                  pct(o, "unknown_rejected_at_5pct_known_mean")}},
                "Each class left out of training in turn, its clips of the held-out actor scored as unknown; the "
                "outer split's choice, limits from an inner cross-validation of it.",
                {discriminator_nested_eval(Dataset::hdm05)});
    }
  }
  if (!cmu.is_null() && cmu.contains("nested")) {
    std::vector<std::string> h = head;
    h.push_back("unknown rejected");
    h.push_back("AUROC");
    h.push_back("chosen");
    doc.table(h, method_rows(cmu["nested"], true),
              "CMU, " + std::to_string(ctx.config.disc_repeats) +
                  " random 70/30 splits by trial (mean ± sd over splits); unknown: the held-out styles.",
              {discriminator_nested_eval(Dataset::cmu)});
    if (cmu.contains("nested_leave_one_subject_out")) {
      std::vector<std::string> hl = head;
      hl.push_back("chosen");
      doc.table(hl, method_rows(cmu["nested_leave_one_subject_out"], false),
                "CMU, leave one subject out (styles with two or more subjects; inner folds by trial where a style is "
                "left with one subject).",
                {discriminator_nested_eval(Dataset::cmu)});
    }
  }
}

}  // namespace motiongen::reproduce
