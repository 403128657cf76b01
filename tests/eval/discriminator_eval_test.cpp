#include "motiongen/eval/discriminator_eval.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "motiongen/mocap/dataset.h"
#include "support/test_data.h"

namespace motiongen::eval {
namespace {

// Three HDM05 classes, each left out of training in turn with one actor's
// known clips held out: the per-run figures agree with the decisions behind
// them, and every left-out clip is "taken for" one of the trained styles.
TEST(OpenSet, RunsAgreeWithTheirDecisionsAndSayWhatUnseenClipsAreTakenFor) {
  MOTIONGEN_REQUIRE_DATA();
  const Manifest& m = test::manifest();
  DatasetFilter f;
  f.dataset = "HDM05";
  f.styles = {"squat", "hop", "rotate"};
  f.subjects = {"bd", "bk", "dg"};
  const std::vector<DatasetClip> clips = load_dataset(m, m.root, f);
  discriminator::Settings s;
  s.calibration_folds = 2;
  std::vector<Decision> decisions;
  const std::vector<OpenSetRun> runs = leave_one_style_out(clips, f.styles, {"bd", "bk", "dg"}, s, {}, &decisions);
  ASSERT_EQ(runs.size(), 3u);
  for (const OpenSetRun& run : runs) {
    SCOPED_TRACE(run.left_out);
    int unknown = 0, rejected = 0, known = 0, known_rejected = 0;
    for (const Decision& d : decisions) {
      if (d.split != "open set, " + run.left_out + " left out") continue;
      if (d.known) {
        ++known;
        known_rejected += d.accepted ? 0 : 1;
        EXPECT_NE(d.truth, run.left_out);
      } else {
        ++unknown;
        rejected += d.accepted ? 0 : 1;
        EXPECT_EQ(d.truth, run.left_out);
        EXPECT_NE(d.nearest, run.left_out);  // the model does not know it
      }
    }
    ASSERT_GT(unknown, 0);
    ASSERT_GT(known, 0);
    EXPECT_EQ(run.unknown_clips, unknown);
    EXPECT_DOUBLE_EQ(run.unknown_reject_calibrated, rejected / static_cast<double>(unknown));
    EXPECT_DOUBLE_EQ(run.false_reject_calibrated, known_rejected / static_cast<double>(known));
    int taken = 0;
    for (std::size_t i = 0; i < run.taken_for.size(); ++i) {
      EXPECT_NE(run.taken_for[i].first, run.left_out);
      EXPECT_NE(std::find(f.styles.begin(), f.styles.end(), run.taken_for[i].first), f.styles.end());
      if (i > 0) {
        EXPECT_GE(run.taken_for[i - 1].second, run.taken_for[i].second);  // most frequent first
      }
      taken += run.taken_for[i].second;
    }
    EXPECT_EQ(taken, unknown);
  }
  const std::string csv = open_set_csv(runs);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "left_out,held_out_subject,unknown_clips,unknown_rejected_calibrated,unknown_rejected_paper,"
            "known_rejected_calibrated,known_rejected_paper,taken_for");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_EQ(csv.find("\n\"squat\",\"bd\","), csv.find('\n'));
  std::string taken;  // "hop:12;rotate:3", the row's last cell
  for (const auto& [style, n] : runs[0].taken_for)
    taken += (taken.empty() ? "" : ";") + style + ":" + std::to_string(n);
  const std::string first_row = csv.substr(csv.find('\n') + 1, csv.find('\n', csv.find('\n') + 1) - csv.find('\n') - 1);
  EXPECT_EQ(first_row.substr(first_row.rfind(',') + 1), "\"" + taken + "\"");
  DiscriminatorReport rep;
  rep.open_set = runs;
  const nlohmann::json j = nlohmann::json::parse(report_json(rep));
  EXPECT_EQ(j["open_set"]["runs"][0]["taken_for"][0][0], runs[0].taken_for[0].first);
}

}  // namespace
}  // namespace motiongen::eval
