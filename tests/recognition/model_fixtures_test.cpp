// Recognizer files written by older motiongen builds (tests/fixtures/models/,
// README.md there says which commit wrote each and how) load with today's
// reader and score the query clips as the old build did, recorded from its
// `recognize --json`.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "motiongen/mocap/motion_file.h"
#include "motiongen/recognition/recognizer.h"

namespace motiongen::recognition {
namespace {

const std::string kFixtures = std::string(MOTIONGEN_SOURCE_DIR) + "/tests/fixtures";

struct Fixture {
  const char* model;     // under tests/fixtures/models/
  const char* expected;  // the old build's `recognize --json` lines for the query clips
};

const Fixture kFixturesList[] = {
    {"recog_v1_487a0bc.recog", "recog_v1_487a0bc.recognize.jsonl"},
};

// Scores are sums of float DTW distances (a kernel's summation order may
// change): equal to 1e-4 relative.
void expect_close(double got, const nlohmann::json& want, const std::string& what) {
  const double w = want.get<double>();
  EXPECT_NEAR(got, w, 1e-4 * std::abs(w) + 1e-12) << what;
}

TEST(RecognizerFixtures, OldFilesLoadAndScoreAsTheirBuildDid) {
  for (const Fixture& f : kFixturesList) {
    const Recognizer r = load_recognizer(kFixtures + "/models/" + f.model);
    std::ifstream in(kFixtures + "/models/" + f.expected);
    ASSERT_TRUE(in) << f.expected;
    int lines = 0;
    for (std::string text; std::getline(in, text);) {
      if (text.empty()) continue;
      ++lines;
      const nlohmann::json want = nlohmann::json::parse(text);
      const std::string file = want.at("file").get<std::string>();
      LoadOptions opt;
      opt.asf = kFixtures + "/clips/synthetic.asf";
      const RecognizerResult got = r.recognize(load_motion(kFixtures + "/" + file, opt));
      EXPECT_EQ(r.method->spec().label(), want.at("method").get<std::string>()) << f.model;
      EXPECT_EQ(got.style, want.at("nearest_style").get<std::string>()) << file;
      EXPECT_EQ(got.accepted, want.at("accepted").get<bool>()) << file;
      expect_close(got.limit, want.at("limit"), file + " limit");
      for (std::size_t s = 0; s < r.styles().size(); ++s)
        expect_close(got.scores.score[s], want.at("scores").at(r.styles()[s]), file + " " + r.styles()[s]);
    }
    EXPECT_EQ(lines, 2) << f.expected;
  }
}

}  // namespace
}  // namespace motiongen::recognition
