// Discriminator model files written by older motiongen versions
// (tests/fixtures/models/, README.md there says which commit wrote each and
// how) load with today's reader and recognise the query clips as the old code
// did, recorded from its `recognize --json`.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mocap/temp_dir.h"
#include "motiongen/discriminator/discriminator.h"
#include "motiongen/mocap/container.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/motion_file.h"
#include "support/model_files.h"

namespace motiongen::discriminator {
namespace {

const std::string kFixtures = std::string(MOTIONGEN_SOURCE_DIR) + "/tests/fixtures";

struct Fixture {
  const char* model;     // under tests/fixtures/models/
  const char* expected;  // the old build's `recognize --json` lines for the query clips
  std::uint32_t version;
};

const Fixture kFixturesList[] = {
    {"disc_v1_48cf629.disc", "disc_v1_48cf629.recognize.jsonl", 1},
    {"disc_v2_57e4a95.disc", "disc_v2_57e4a95.recognize.jsonl", 2},
};

std::string models(const std::string& name) { return kFixtures + "/models/" + name; }

std::vector<nlohmann::json> read_lines(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<nlohmann::json> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

Clip query(const nlohmann::json& line) {
  const std::string file = line.at("file").get<std::string>();
  LoadOptions opt;
  opt.asf = kFixtures + "/clips/synthetic.asf";
  return load_motion(kFixtures + "/clips/" + file.substr(file.rfind('/') + 1), opt);
}

// Distances are float DTW sums (the kernel's lane layout and summation order
// changed since these files were written): equal to 1e-4 relative.
void expect_close(double got, const nlohmann::json& want, const std::string& what) {
  const double w = want.get<double>();
  EXPECT_NEAR(got, w, 1e-4 * std::abs(w) + 1e-12) << what;
}

// Today's recognition of the line's clip against what the old build printed:
// styles, acceptance and votes exactly, distances and thresholds closely.
void expect_same_recognition(const Model& model, const nlohmann::json& want) {
  const Recognition r = recognize(model, query(want));
  const std::string file = want.at("file").get<std::string>();
  SCOPED_TRACE(file);
  const Rule rule = want.at("rule").get<std::string>() == "paper" ? Rule::paper : Rule::calibrated;
  const std::string nearest = model.styles[static_cast<std::size_t>(r.style(rule))];
  EXPECT_EQ(r.accepted(rule), want.at("accepted").get<bool>());
  EXPECT_EQ(nearest, want.at("nearest_style").get<std::string>());
  EXPECT_EQ(want.at("style").is_null() ? "" : want.at("style").get<std::string>(), r.accepted(rule) ? nearest : "");
  ASSERT_EQ(want.at("votes").size(), model.styles.size());
  for (std::size_t i = 0; i < model.styles.size(); ++i)
    EXPECT_EQ(r.votes[i], want.at("votes").at(model.styles[i]).get<int>()) << model.styles[i];
  expect_close(rule == Rule::paper ? r.paper_threshold : calibrated_vote_threshold(model, r), want.at("threshold"),
               "threshold");
  const nlohmann::json& paper = want.at("paper");
  EXPECT_EQ(r.accepted_paper, paper.at("accepted").get<bool>());
  EXPECT_EQ(model.styles[static_cast<std::size_t>(r.best)], paper.at("style").get<std::string>());
  expect_close(r.paper_threshold, paper.at("threshold"), "paper threshold");
  const nlohmann::json& cal = want.at("calibrated");
  EXPECT_EQ(r.accepted_calibrated, cal.at("accepted").get<bool>());
  EXPECT_EQ(model.styles[static_cast<std::size_t>(r.nearest)], cal.at("style").get<std::string>());
  expect_close(r.nearest_agreement, cal.at("agreement"), "agreement");
  expect_close(r.nearest_distance, cal.at("distance"), "distance");
  if (cal.contains("novelty")) expect_close(r.novelty, cal.at("novelty"), "novelty");
  if (cal.contains("max_novelty")) expect_close(model.novelty_limit, cal.at("max_novelty"), "max_novelty");
  if (cal.contains("min_agreement")) expect_close(model.agreement_threshold, cal.at("min_agreement"), "min_agreement");
  if (cal.contains("max_distance"))
    expect_close(model.distance_limit[static_cast<std::size_t>(r.nearest)], cal.at("max_distance"), "max_distance");
  const nlohmann::json& windows = want.at("windows");
  ASSERT_EQ(r.window_votes.size(), windows.size());
  EXPECT_EQ(r.windows, static_cast<int>(windows.size()));
  for (std::size_t w = 0; w < windows.size(); ++w) {
    const WindowVotes& got = r.window_votes[w];
    EXPECT_EQ(got.start, windows[w].at("start").get<int>());
    EXPECT_EQ(model.styles[static_cast<std::size_t>(got.style)], windows[w].at("style").get<std::string>());
    for (std::size_t i = 0; i < model.styles.size(); ++i)
      EXPECT_EQ(got.votes[i], windows[w].at("votes").at(model.styles[i]).get<int>()) << "window " << w;
  }
}

TEST(ModelFixtures, OldFilesRecogniseAsTheyDid) {
  for (const Fixture& f : kFixturesList) {
    SCOPED_TRACE(f.model);
    std::uint32_t version = 0;
    read_container(models(f.model), {"MOTIONGEN-DISC\n\0", 2, "discriminator model"}, &version);
    EXPECT_EQ(version, f.version);
    const Model model = load(models(f.model));
    EXPECT_EQ(model.legacy_rule, f.version == 1);
    EXPECT_EQ(model.settings.short_crop, 0);  // written before the short-clip choice: whole short clips
    EXPECT_FALSE(model.settings.root_motion);
    const std::vector<nlohmann::json> lines = read_lines(models(f.expected));
    ASSERT_EQ(lines.size(), 2u);
    for (const nlohmann::json& line : lines) expect_same_recognition(model, line);
  }
}

TEST(ModelFixtures, VersionOneFileDecidesWithItsOwnLimits) {
  // The version-1 file (one template per style, agreement and per-style
  // distance limits): both of its limits decide, whatever values they hold.
  const std::string original = models("disc_v1_48cf629.disc");
  const Model model = load(original);
  EXPECT_TRUE(model.legacy_rule);
  EXPECT_EQ(model.template_style, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(model.templates.size(), model.styles.size() * model.channels.size());
  EXPECT_EQ(model.distance_limit.size(), model.styles.size());
  const ContainerKind v1{"MOTIONGEN-DISC\n\0", 1, "discriminator model"};
  nlohmann::json j = nlohmann::json::from_cbor(read_container(original, v1));
  test::TempDir dir;
  const std::string path = dir / "limits.disc";
  auto with_limits = [&](double agreement, double distance) {
    j["agreement_threshold"] = agreement;
    j["distance_limit"] = std::vector<double>(model.styles.size(), distance);
    const std::vector<std::uint8_t> cbor = nlohmann::json::to_cbor(j);
    write_container(path, v1, std::string(cbor.begin(), cbor.end()));
    return load(path);
  };
  const Clip clip = query(read_lines(models("disc_v1_48cf629.recognize.jsonl")).at(0));
  const Recognition r = recognize(with_limits(0.0, 1e9), clip);
  EXPECT_EQ(r.votes, recognize(model, clip).votes);
  EXPECT_TRUE(r.accepted_calibrated);                                         // neither limit binds
  EXPECT_FALSE(recognize(with_limits(2.0, 1e9), clip).accepted_calibrated);   // more than every vote
  EXPECT_FALSE(recognize(with_limits(0.0, 1e-9), clip).accepted_calibrated);  // beyond the distance limit
  const Model strict = with_limits(2.0, 1e9);
  EXPECT_DOUBLE_EQ(calibrated_vote_threshold(strict, r),
                   2.0 * static_cast<double>(strict.crucial_channels.size()) * r.windows);
}

TEST(ModelFixtures, NewerVersionIsRefusedNamingTheFile) {
  // A checked-in file with its version field set one past what this build
  // reads (CRC recomputed, so only the version is wrong).
  std::string bytes = read_file(models("disc_v2_57e4a95.disc"));
  ASSERT_GT(bytes.size(), 32u);
  bytes = test::with_container_version(bytes, 3);
  test::TempDir dir;
  const std::string path = dir.write("future.disc", bytes);
  try {
    load(path);
    ADD_FAILURE() << "a version-3 file loaded";
  } catch (const Error& e) {
    EXPECT_NE(e.reason().find("version 3 is not supported"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace motiongen::discriminator
