// `eval discriminator` as one call: the protocol of a database (protocols.h)
// on a manifest, and the tables and figures written from its report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motiongen/eval/discriminator_eval.h"
#include "motiongen/eval/nested_eval.h"
#include "motiongen/eval/protocols.h"
#include "motiongen/mocap/manifest.h"

namespace motiongen::eval {

struct DiscriminatorProtocolSettings {
  Dataset dataset = Dataset::cmu;
  int repeats = kCmuRandomSplits;  // CMU: random splits by trial
  unsigned seed = 1;               // ... and their seed
  discriminator::Settings discriminator;
  // "full" or "quick" (recognition::named_grid): the nested protocol, every
  // setting and the method chosen inside each outer training split, with
  // `discriminator` as the base of what the grid does not vary; "off": the
  // protocol for `discriminator` as given (its figures are only as honest as
  // the way the settings were picked).
  std::string auto_grid = "full";
};

struct DiscriminatorProtocolResult {
  // CMU: random splits; HDM05: leave-one-actor-out and the open-set runs.
  // Its decisions also hold those of leave_one_subject_out.
  DiscriminatorReport report;
  // CMU: leave-one-subject-out on the styles with two or more subjects.
  std::optional<DiscriminatorReport> leave_one_subject_out;
  // The nested protocol (auto_grid != "off"; `report` is then left empty):
  // the main splits (HDM05 with the open-set runs) and CMU's
  // leave-one-subject-out.
  std::optional<NestedReport> nested, nested_leave_one_subject_out;
  std::string summary_json() const;  // summary.json (2-space indented, with a final newline)
};

// Reads the database's clips from the manifest and runs its protocol.
DiscriminatorProtocolResult run_discriminator_protocol(const Manifest& manifest,
                                                       const DiscriminatorProtocolSettings& settings, const Log& log);

// Per-style accuracy of each method (per_style.csv).
std::string per_style_csv(const DiscriminatorReport& report);
// One method's confusion matrix, the last column "rejected" (confusion_NAME.csv).
std::string confusion_csv(const DiscriminatorReport& report, const MethodScore& method);
// The same for any styles and [true][named + rejected] counts.
std::string confusion_csv(const std::vector<std::string>& styles, const std::vector<std::vector<int>>& confusion);
// Alg. 2's per-DOF accuracy and the crucial joints (like the paper's Table 2).
std::string crucial_joints_csv(const discriminator::Model& model);

// Writes summary.json, decisions.csv, open_set.csv (when there are runs), the
// tables above and the figures (confusion matrices; on CMU the Fig. 5
// templates) into `dir`. Returns false when a figure could not be drawn
// (gnuplot missing or failed; its data and script are there).
bool write_discriminator_protocol(const DiscriminatorProtocolResult& result, const std::string& dir);

}  // namespace motiongen::eval
