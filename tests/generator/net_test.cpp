// The torch module against PyTorch (tests/golden/gru_tiny.json), on both inference paths.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "motiongen/generator/generator.h"

namespace motiongen::generator {
namespace {

TEST(GeneratorGolden, GruForwardEqualsPyTorch) {
  std::ifstream in(std::string(MOTIONGEN_SOURCE_DIR) + "/tests/golden/gru_tiny.json");
  ASSERT_TRUE(in);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["cases"].size(), 2u);
  for (const auto& c : j["cases"]) {
    Settings s;
    s.arch = c["residual"].get<bool>() ? Arch::residual : Arch::paper;
    s.relu_output = c["relu"].get<bool>();
    s.layers = c["layers"].get<int>();
    s.hidden = c["hidden"].get<int>();
    s.dropout = 0;
    std::vector<std::string> names;
    for (int k = 0; k < c["features"].get<int>(); ++k) names.push_back("f" + std::to_string(k));
    std::vector<std::pair<std::string, std::vector<float>>> tensors;
    for (const auto& [name, data] : c["tensors"].items()) tensors.emplace_back(name, data.get<std::vector<float>>());
    Model m = Model::from_parameters(s, names, tensors);
    EXPECT_EQ(m.inference(), Inference::fast);
    for (const Inference inf : {Inference::fast, Inference::libtorch}) {
      m.set_inference(inf);
      const auto got = m.next_frame(c["input"].get<std::vector<float>>(), c["frames"].get<int>());
      const auto want = c["output"].get<std::vector<float>>();
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t k = 0; k < got.size(); ++k)
        EXPECT_NEAR(got[k], want[k], 1e-5) << "output " << k << (inf == Inference::fast ? " (fast)" : " (libtorch)");
    }
  }
}

}  // namespace
}  // namespace motiongen::generator
