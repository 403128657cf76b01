#include "motiongen/eval/discriminator_protocol.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace motiongen::eval {
namespace {

DiscriminatorReport two_style_report() {
  DiscriminatorReport report;
  report.dataset = "hdm05";
  report.styles = {"hop", "grab, high"};
  MethodScore method;
  method.name = "paper";
  method.confusion = {{3, 1, 0}, {0, 2, 2}};  // [true][recognised], last column rejected
  report.methods = {method};
  report.first_model.channels = {"lfemur.rx", "rtibia.rx"};
  report.first_model.diagnostics.channel_accuracy = {0.5, 1.0};
  report.first_model.crucial_joints = {"rtibia"};
  return report;
}

TEST(DiscriminatorProtocol, PerStyleAccuracyIsTheConfusionDiagonalOverItsRow) {
  EXPECT_EQ(per_style_csv(two_style_report()), "style,paper\nhop,0.750000\n\"grab, high\",0.500000\n");
}

TEST(DiscriminatorProtocol, ConfusionCsvEndsWithTheRejectedColumn) {
  const DiscriminatorReport report = two_style_report();
  EXPECT_EQ(confusion_csv(report, report.methods[0]),
            "true\\recognised,hop,\"grab, high\",rejected\nhop,3,1,0\n\"grab, high\",0,2,2\n");
}

TEST(DiscriminatorProtocol, CrucialJointsTableMarksTheCrucialOnes) {
  discriminator::Model model = two_style_report().first_model;
  EXPECT_EQ(crucial_joints_csv(model),
            "joint,dof,alg2_accuracy,crucial\nlfemur,rx,0.500000,no\nrtibia,rx,1.000000,yes\n");
  model.diagnostics.channel_accuracy_oof = {0.25, 0.75};
  EXPECT_EQ(crucial_joints_csv(model),
            "joint,dof,alg2_accuracy,held_out_accuracy,crucial\nlfemur,rx,0.500000,0.250000,no\nrtibia,rx,1.000000,0."
            "750000,yes\n");
}

TEST(DiscriminatorProtocol, SummarySaysWhatTheSplitsMeasure) {
  DiscriminatorProtocolResult result;
  result.report = two_style_report();
  const nlohmann::json summary = nlohmann::json::parse(result.summary_json());
  EXPECT_EQ(summary["what_the_splits_measure"], what_the_splits_measure(Dataset::hdm05));
  EXPECT_FALSE(summary.contains("leave_one_subject_out"));
  result.report.dataset = "cmu";
  result.leave_one_subject_out = two_style_report();
  EXPECT_TRUE(nlohmann::json::parse(result.summary_json()).contains("leave_one_subject_out"));
}

TEST(DiscriminatorProtocol, WritesItsTables) {
  DiscriminatorProtocolResult result;
  result.report = two_style_report();
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("motiongen_protocol_test_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  write_discriminator_protocol(result, dir);  // figures need gnuplot; the tables do not
  for (const char* file :
       {"summary.json", "decisions.csv", "per_style.csv", "confusion_paper.csv", "crucial_joints.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  EXPECT_FALSE(std::filesystem::exists(dir + "/open_set.csv"));
  std::ifstream in(dir + "/per_style.csv");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), per_style_csv(result.report));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace motiongen::eval
