// results.md: the summary quotes the jobs' numbers with their fields,
// command and commit; tables are followed by their commands.
#include "reproduce/report.h"

#include "report_fixture.h"

namespace motiongen::reproduce {
namespace {

using Results = ReportFixture;

TEST_F(Results, SummaryQuotesEachFigureWithItsSource) {
  write_reproduction_report(ctx_, plan_);
  const std::string md = read("results.md");
  const std::string commit = std::string("`") + source_commit() + "`";
  EXPECT_EQ(md.rfind("# Results\n", 0), 0u) << md;
  EXPECT_NE(md.find("at commit " + commit), std::string::npos);
  EXPECT_NE(
      md.find("| Generator, held-out walks, residual, first seed: model RMSE deg / normalised MSE at h = 50, 100 frames"
              " | 4.60 / 0.0530; 4.75 / 0.0670"
              " | `results/goal-walk-residual.json` model.rmse_deg[0], model.mse[0], model.rmse_deg[1], model.mse[1]"
              " | `motiongen eval generator DIR/bank/walk.gen --style walk` | " +
              commit + " |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| 0.0123 / 0.0020; 3.21 / 0.50 | `results/table5-run-residual.json` mse.mean, mse.sd, "
                    "rmse_deg.mean, rmse_deg.sd |"),
            std::string::npos);
  EXPECT_NE(md.find("| 91.3 / 7.7 / 95.3 / 94.0 / 93.3 | `disc-cmu-paper/summary.json` 100 × "
                    "discriminator_calibrated.accuracy.mean, "),
            std::string::npos);
  EXPECT_NE(md.find("| Discriminator, nested, CMU random splits: auto, accepted and right mean / sd, closed set, known "
                    "rejected, unknown rejected, %; AUROC | 88.1 / 9.9 / 97.3 / 10.7 / 77.0 / 0.913 | "
                    "`disc-cmu-nested/summary.json` 100 × nested.methods[0].accuracy_mean, "),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("Discriminator, nested, HDM05"), std::string::npos) << "a job not in the plan is not quoted";
  EXPECT_EQ(md.find("Table 5, walk, residual"), std::string::npos) << "a failed job is not quoted";
}

TEST_F(Results, TablesAreFollowedByTheirCommandsAndNoFigures) {
  write_reproduction_report(ctx_, plan_);
  const std::string md = read("results.md");
  EXPECT_NE(md.find("| model | 4.60 / 0.0530 | 4.75 / 0.0670 |"), std::string::npos);
  EXPECT_NE(md.find(std::string("Measured at commit `") + source_commit() +
                    "` by `motiongen eval reconstruction DIR/bank/run.gen --style run`."),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("!["), std::string::npos);
  EXPECT_EQ(md.find(ctx_.dir + "/bank"), std::string::npos) << "commands name the output folder DIR";
}

TEST(SourceCommit, IsAShortHashOrUnknown) {
  const std::string commit = source_commit();
  EXPECT_TRUE(commit == "unknown" ||
              (commit.size() >= 7 && commit.find_first_not_of("0123456789abcdef") == std::string::npos))
      << commit;
}

}  // namespace
}  // namespace motiongen::reproduce
