// The reproduction report, made of the jobs' own outputs: DIR/report.md and
// DIR/index.html (every table next to the paper's numbers, figures under
// DIR/figures/), and DIR/results.md, the measured figures in the form of the
// project's docs/results.md, each with its command and commit.
#pragma once

#include <string>
#include <vector>

#include "motiongen/reproduce/reproduce.h"
#include "reproduce/plan.h"

namespace motiongen::reproduce {

struct ReportContext {
  std::string dir, manifest, command;  // absolute folder and manifest; the command as given
  unsigned seed = 1;
  ReproduceConfig config;
  double seconds = 0;              // wall-clock time of the whole run
  std::vector<std::string> notes;  // what could not be reproduced, and why
};

// The git commit of the source tree the library was built from ("unknown"
// when it was not built from a git checkout).
const char* source_commit();

void write_reproduction_report(const ReportContext& ctx, const Plan& plan);

}  // namespace motiongen::reproduce
