// report.md and index.html from the jobs' outputs.
#include "reproduce/report.h"

#include "report_fixture.h"

namespace motiongen::reproduce {
namespace {

using Report = ReportFixture;

TEST_F(Report, TablesCarryTheJobsNumbers) {
  write_reproduction_report(ctx_, plan_);
  const std::string md = read("report.md");
  EXPECT_NE(md.find("| model | 4.60 / 0.0530 | 4.75 / 0.0670 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| ours, residual | - | 0.0123 ± 0.0020 | - | 3.21 ± 0.50 |"), std::string::npos);
  EXPECT_NE(
      md.find("| CMU, the paper's: Euler + Alg. 1, one template (random splits by trial) | 60.0 ± 10.0 | 91.3 ± 7.7 |"),
      std::string::npos);
  EXPECT_NE(md.find("| ours, CMU | root, lfemur |"), std::string::npos);
  EXPECT_NE(md.find("Mode: tiny; seed 1;"), std::string::npos);
  EXPECT_NE(md.find("- job table5-walk-residual failed (see logs/table5-walk-residual.log)"), std::string::npos);
  EXPECT_NE(md.find("| goal-walk-residual | done | 0 s | motiongen eval generator "), std::string::npos);
  EXPECT_EQ(md.find("Measured at commit"), std::string::npos) << "commands and commits belong to results.md";
  EXPECT_NE(read("index.html").find("4.60 / 0.0530"), std::string::npos);
}

TEST_F(Report, TheNestedSectionComesFirstWithEveryMethod) {
  write_reproduction_report(ctx_, plan_);
  const std::string md = read("report.md");
  const std::size_t nested = md.find("## Discriminator, nested"),
                    given = md.find("## Discriminator with settings given");
  ASSERT_NE(nested, std::string::npos) << md;
  ASSERT_NE(given, std::string::npos);
  EXPECT_LT(nested, given);
  EXPECT_NE(md.find("| auto | 88.1 ± 9.9 | 87.0 % | 97.3 % | 10.7 % | 77.0 % | 0.913 | minirocket expmap w240/120 "
                    "resampled 120 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| svm | 94.7 ± 0.0 | 94.7 % | 94.7 % | 0.0 % | - | - | - |"), std::string::npos);
  EXPECT_NE(md.find("CMU, leave one subject out"), std::string::npos);
  EXPECT_EQ(md.find("HDM05, leave one actor out (mean"), std::string::npos) << "no HDM05 nested job in this plan";
}

TEST_F(Report, TheBenchmarkHasItsThreeDimensionalRows) {
  write_reproduction_report(ctx_, plan_);
  const std::string md = read("report.md");
  EXPECT_NE(md.find("| 6-action mean, 8 samples, model | 20.0 | 40.0 | 80.0 | 90.0 | 120.0 | 150.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| LTD published, 8 samples (8 actions) | 11.3 | 19.8 | 36.9 | 45.5 | - | 92.7 |"),
            std::string::npos);
  EXPECT_NE(md.find("| PGBIG, whole test set (8 actions) | 7.6 |"), std::string::npos);
  EXPECT_EQ(md.find("whole test set, model |"), std::string::npos) << "no row for a missing model";
}

TEST_F(Report, GoalsAndMissingResults) {
  write_reproduction_report(ctx_, plan_);
  const std::string md = read("report.md");
  EXPECT_NE(md.find("| walk, residual, seed 1 | yes |"), std::string::npos);
  EXPECT_NE(md.find("| walk, residual, seed 2 | - |"), std::string::npos);
  EXPECT_NE(md.find("| ours, paper | - | - | - | - |"), std::string::npos);
}

}  // namespace
}  // namespace motiongen::reproduce
