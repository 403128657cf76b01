// The CMU-Mocap benchmark protocol against numpy (test vectors made by
// tests/golden/make_cmu_mocap_golden.py) and against the zero-velocity row of
// a re-run of the reference protocol on this data (the numbers).
#include "motiongen/eval/cmu_mocap.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "motiongen/mocap/error.h"
#include "support/test_data.h"

namespace motiongen::eval {
namespace {

nlohmann::json golden() {
  std::ifstream in(std::string(MOTIONGEN_SOURCE_DIR) + "/tests/golden/cmu_mocap.json");
  return nlohmann::json::parse(in);
}

TEST(CmuMocap, LegacyRandomStateMatchesNumpy) {
  const auto j = golden();
  LegacyRandomState a(1234567890u);
  for (int v : j["randint_0_1000"]) EXPECT_EQ(a.randint(0, 1000), v);
  LegacyRandomState b(42u);
  for (int v : j["randint_5_7_seed42"]) EXPECT_EQ(b.randint(5, 7), v);
}

TEST(CmuMocap, ExpmapToEulerMatchesTheReferenceCode) {
  const nlohmann::json g = golden();  // outlives the loop (a temporary's element would not)
  for (const auto& c : g.at("euler")) {
    const auto r = c["expmap"].get<std::vector<double>>();
    const auto want = c["euler"].get<std::vector<double>>();
    const auto got = expmap_to_euler(r.data());
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[static_cast<std::size_t>(k)], want[static_cast<std::size_t>(k)], 1e-9);
  }
}

TEST(CmuMocap, ReaderKeepsEveryOtherRowAndStartsMatchNumpy) {
  MOTIONGEN_REQUIRE_DATA();
  const nlohmann::json g = golden();
  for (const auto& [action, a] : g.at("actions").items()) {
    SCOPED_TRACE(action);
    const ExpmapSequence s =
        load_expmap_txt(test::data_path("prediction/cmu_mocap/test/" + action + "/" + action + "_1.txt"));
    EXPECT_EQ(s.values, 117);
    EXPECT_EQ(s.frames, a["n"].get<int>());
    EXPECT_EQ(benchmark_starts(s.frames), a["starts"].get<std::vector<int>>());
  }
}

TEST(CmuMocap, ZeroVelocityAgreesWithTheReferenceRunToTwoDecimals) {
  MOTIONGEN_REQUIRE_DATA();
  const std::map<std::string, std::vector<double>> want = {{"walking", {0.407, 0.602, 0.832, 0.951, 1.085, 1.338}},
                                                           {"running", {0.563, 0.995, 1.381, 1.459, 1.573, 1.543}},
                                                           {"soccer", {0.274, 0.477, 0.922, 1.096, 1.362, 1.839}},
                                                           {"basketball", {0.488, 0.821, 1.404, 1.640, 2.048, 2.831}},
                                                           {"washwindow", {0.340, 0.567, 0.896, 1.093, 1.301, 1.468}},
                                                           {"jumping", {0.363, 0.616, 1.484, 1.683, 1.988, 2.027}}};
  const std::vector<double> want_mean = {0.406, 0.680, 1.153, 1.320, 1.560, 1.841};
  std::vector<double> mean(6, 0.0);
  for (const auto& [action, row] : want) {
    SCOPED_TRACE(action);
    const ExpmapSequence s =
        load_expmap_txt(test::data_path("prediction/cmu_mocap/test/" + action + "/" + action + "_1.txt"));
    const auto err = mean_error(s, benchmark_starts(s.frames), zero_velocity_prediction);
    for (std::size_t k = 0; k < kReportFrames.size(); ++k) {
      const double got = err[static_cast<std::size_t>(kReportFrames[k])];
      EXPECT_NEAR(got, row[k], 0.005) << "frame " << kReportFrames[k];
      mean[k] += got / 6;
    }
  }
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(mean[k], want_mean[k], 0.005);
}

nlohmann::json golden_3d() {
  std::ifstream in(std::string(MOTIONGEN_SOURCE_DIR) + "/tests/golden/cmu_mocap_3d.json");
  return nlohmann::json::parse(in);
}

// Forward kinematics and the zero-velocity 3D error against numpy
// (tests/golden/make_cmu_mocap_3d_golden.py), 1e-4 relative.
TEST(CmuMocap3d, PositionsAndZeroVelocityErrorMatchTheReferenceScript) {
  MOTIONGEN_REQUIRE_DATA();
  const auto j = golden_3d();
  for (const std::string& action : benchmark_actions()) {
    SCOPED_TRACE(action);
    const ExpmapSequence s =
        load_expmap_txt(test::data_path("prediction/cmu_mocap/test/" + action + "/" + action + "_1.txt"));
    if (action == "walking") {
      std::vector<double> xyz(3 * kFkJoints);
      benchmark_positions(s.row(0), s.values, xyz.data());
      const auto& want = j["walking_frame0_positions"];
      ASSERT_EQ(want.size(), static_cast<std::size_t>(kFkJoints));
      for (int q = 0; q < kFkJoints; ++q)
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(xyz[static_cast<std::size_t>(3 * q + k)], want[q][k].get<double>(), 1e-6) << "joint " << q;
    }
    const auto& a = j["actions"][action];
    const auto eight = mean_error_3d(s, benchmark_starts_3d(s.frames), zero_velocity_prediction);
    const auto every = mean_error_3d(s, every_start_3d(s.frames), zero_velocity_prediction);
    EXPECT_EQ(static_cast<int>(every_start_3d(s.frames).size()), a["windows_all"].get<int>());
    for (int f = 0; f < kPredicted; ++f) {
      const double w8 = a["zero_velocity_8"][f].get<double>(), wall = a["zero_velocity_all"][f].get<double>();
      EXPECT_NEAR(eight[static_cast<std::size_t>(f)], w8, 1e-4 * w8) << "frame " << f;
      EXPECT_NEAR(every[static_cast<std::size_t>(f)], wall, 1e-4 * wall) << "frame " << f;
    }
  }
}

TEST(CmuMocap3d, ThePredictionOfTheTruthScoresZeroAndTheRootIsNotApplied) {
  MOTIONGEN_REQUIRE_DATA();
  const ExpmapSequence s = load_expmap_txt(test::data_path("prediction/cmu_mocap/test/walking/walking_1.txt"));
  const Predictor truth = [&](const double* observed, int frames, int values) {
    const double* next = observed + static_cast<std::ptrdiff_t>(frames) * values;
    return std::vector<double>(next, next + static_cast<std::ptrdiff_t>(kPredicted) * values);
  };
  for (double e : mean_error_3d(s, every_start_3d(s.frames), truth)) EXPECT_EQ(e, 0.0);
  // Moving and turning the whole body (the first two triples) changes no position.
  std::vector<double> row(s.row(10), s.row(10) + s.values), moved = row;
  for (int k = 0; k < 6; ++k) moved[static_cast<std::size_t>(k)] += 0.7 + k;
  EXPECT_EQ(sample_error_3d(row.data(), moved.data(), 1, s.values)[0], 0.0);
  // Bending the left knee (joint 3's rotation) moves the foot: a positive error.
  moved = row;
  moved[3 + 3 * 3] += 0.5;
  EXPECT_GT(sample_error_3d(row.data(), moved.data(), 1, s.values)[0], 1.0);
  EXPECT_THROW(benchmark_positions(row.data(), 60, moved.data()), Error);
}

TEST(CmuMocap, MalformedRowsNameTheLine) {
  try {
    parse_expmap_txt("1,2,3\n4,5,6\n7,x,9\n", 1);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 3);
  }
  try {
    parse_expmap_txt("1,2,3\n4,5\n7,8,9\n", 1);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 2);
  }
  EXPECT_THROW(parse_expmap_txt(""), Error);
  EXPECT_EQ(parse_expmap_txt("1,2\n3,4\n5,6\n").frames, 2);  // rows 0 and 2
}

}  // namespace
}  // namespace motiongen::eval
