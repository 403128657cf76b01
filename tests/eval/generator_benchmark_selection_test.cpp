// Model selection for the CMU-Mocap benchmark: validation carved from the
// train split by file, and never a test file read (a poisoned test split).
#include "motiongen/eval/benchmark_selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "motiongen/mocap/error.h"

namespace motiongen::eval {
namespace {

namespace fs = std::filesystem;

// A benchmark-like folder: train/<action>/<action>_<k>.txt with smooth
// motion in a few joint dims; test/ holds files that are not the format.
fs::path make_data(const std::string& name) {
  const fs::path root = fs::temp_directory_path() / name;
  fs::remove_all(root);
  const std::vector<std::pair<std::string, int>> actions = {{"alpha", 3}, {"beta", 4}, {"gamma", 1}};
  for (const auto& [action, files] : actions) {
    fs::create_directories(root / "train" / action);
    for (int k = 1; k <= files; ++k) {
      std::ofstream out(root / "train" / action / (action + "_" + std::to_string(k) + ".txt"));
      for (int row = 0; row < 360; ++row) {
        for (int v = 0; v < 117; ++v) {
          double x = 0;
          if (v >= 6 && v < 18) x = 0.5 * std::sin(0.02 * row * (1 + v % 3) + k + v * 0.3 + action.size());
          out << x << (v + 1 < 117 ? "," : "\n");
        }
      }
    }
    fs::create_directories(root / "test" / action);
    std::ofstream(root / "test" / action / (action + "_1.txt")) << "poison: not a benchmark file\n";
  }
  return root;
}

std::vector<BenchmarkCandidate> tiny_candidates() {
  BenchmarkModelSettings gru = benchmark_model_settings(generator::Settings{});
  gru.generator.hidden = 8;
  gru.generator.epochs = 2;
  gru.generator.max_minutes = 0;
  gru.generator.window_stride = 8;
  BenchmarkModelSettings dct = benchmark_model_settings(generator::Settings::dct());
  dct.generator.layers = 2;
  dct.generator.epochs = 2;
  dct.generator.max_minutes = 0;
  dct.generator.window_stride = 8;
  return {{"gru-tiny", gru}, {"dct-tiny", dct}};
}

TEST(BenchmarkSelection, CarvesOneFilePerActionWithEnoughFiles) {
  const fs::path root = make_data("motiongen_select_carve");
  const std::vector<SplitFile> files = load_split(root.string(), "train");
  BenchmarkSelectionSettings s;
  std::vector<SplitFile> train, val, train2, val2;
  carve_validation(files, s, &train, &val);
  carve_validation(files, s, &train2, &val2);
  ASSERT_EQ(val.size(), 2u);  // alpha and beta; gamma has a single file
  EXPECT_EQ(val[0].action, "alpha");
  EXPECT_EQ(val[1].action, "beta");
  EXPECT_EQ(train.size(), files.size() - 2);
  for (std::size_t k = 0; k < val.size(); ++k) {
    EXPECT_EQ(val[k].path, val2[k].path);  // deterministic
    for (const SplitFile& t : train) EXPECT_NE(t.path, val[k].path);
  }
  fs::remove_all(root);
}

TEST(BenchmarkSelection, NeverReadsTheTestSplitAndIsDeterministic) {
  const fs::path root = make_data("motiongen_select_poisoned");
  EXPECT_THROW(check_test_split(root.string()), Error);  // the poison is there
  BenchmarkSelectionSettings s;
  s.candidate_minutes = 0;  // the candidates' own 2 epochs
  s.window_stride = 20;
  const BenchmarkSelection a = select_benchmark_model(root.string(), tiny_candidates(), s);
  const BenchmarkSelection b = select_benchmark_model(root.string(), tiny_candidates(), s);
  ASSERT_EQ(a.candidates.size(), 2u);
  EXPECT_EQ(a.val_files.size(), 2u);
  for (const std::string& f : a.val_files) EXPECT_NE(f.find("/train/"), std::string::npos) << f;
  EXPECT_EQ(a.chosen, b.chosen);
  for (std::size_t i = 0; i < a.candidates.size(); ++i) {
    ASSERT_EQ(a.candidates[i].mean.size(), s.clamp_margins.size());
    for (std::size_t m = 0; m < s.clamp_margins.size(); ++m) {
      EXPECT_TRUE(std::isfinite(a.candidates[i].mean[m]));
      EXPECT_DOUBLE_EQ(a.candidates[i].mean[m], b.candidates[i].mean[m]);
    }
  }
  const auto best = [](const CandidateScore& c) { return c.mean[static_cast<std::size_t>(c.best_margin)]; };
  for (const CandidateScore& c : a.candidates)
    EXPECT_LE(best(a.candidates[static_cast<std::size_t>(a.chosen)]), best(c));
  const BenchmarkModelSettings chosen = a.chosen_settings();
  EXPECT_EQ(chosen.clamp_margin,
            s.clamp_margins[static_cast<std::size_t>(a.candidates[static_cast<std::size_t>(a.chosen)].best_margin)]);
  const nlohmann::json j = nlohmann::json::parse(selection_json(a));
  EXPECT_EQ(j["chosen"], a.candidates[static_cast<std::size_t>(a.chosen)].name);
  EXPECT_EQ(j["candidates"].size(), 2u);
  EXPECT_EQ(j["validation"]["files"].size(), 2u);
  fs::remove_all(root);
}

TEST(BenchmarkSelection, RefusesATrainSplitWithNothingToCarve) {
  const fs::path root = make_data("motiongen_select_small");
  BenchmarkSelectionSettings s;
  s.min_files = 5;  // no action has 5 files
  EXPECT_THROW(select_benchmark_model(root.string(), tiny_candidates(), s), Error);
  s.min_files = 1;
  EXPECT_THROW(s.validate(), Error);
  fs::remove_all(root);
}

}  // namespace
}  // namespace motiongen::eval
