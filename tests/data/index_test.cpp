// data index: a manifest for a folder tree. On the shared data it reproduces
// the shared manifest's frames, rate and SHA-256 for every ASF and AMC file;
// on a small tree, the ASF found for each AMC, labels, and skipped files.
#include "motiongen/data/index.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "mocap/small_files.h"
#include "mocap/temp_dir.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/manifest.h"
#include "support/test_data.h"

namespace motiongen::data {
namespace {

// path -> column -> value.
std::map<std::string, std::map<std::string, std::string>> table(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  for (std::istringstream h(line); std::getline(h, line, '\t');) head.push_back(line);
  std::map<std::string, std::map<std::string, std::string>> out;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::istringstream cells(line);
    std::string cell;
    for (std::size_t i = 0; i < head.size() && std::getline(cells, cell, '\t'); ++i) row[head[i]] = cell;
    out[row["path"]] = row;
  }
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(DataIndex, ReproducesTheSharedManifest) {
  MOTIONGEN_REQUIRE_DATA();
  IndexSettings s;
  s.dir = test::data_dir();
  s.threads = 2;
  const IndexReport r = index_folder(s);
  EXPECT_TRUE(r.skipped.empty()) << r.skipped.front();
  const auto ours = table(r.manifest), shared = table(slurp(test::data_dir() + "/MANIFEST.tsv"));
  int compared = 0;
  for (const auto& [path, row] : shared) {
    if (path.size() < 4 || (path.substr(path.size() - 4) != ".amc" && path.substr(path.size() - 4) != ".asf")) continue;
    ASSERT_TRUE(ours.count(path)) << path;
    const auto& mine = ours.at(path);
    for (const char* key : {"frames", "fps", "sha256", "bytes"})
      EXPECT_EQ(mine.at(key), row.at(key)) << path << " " << key;
    ++compared;
  }
  EXPECT_EQ(compared, 277 + 11);
  EXPECT_EQ(r.amc, 277);
  // The manifest it writes loads as a manifest.
  EXPECT_EQ(parse_manifest(r.manifest, test::data_dir() + "/MANIFEST.tsv").rows.size(), ours.size());
}

TEST(DataIndex, AsfByNameLabelsAndSkippedFiles) {
  test::TempDir dir;
  dir.write("cmu/35/35.asf", test::small_asf());
  dir.write("cmu/35/35_01.amc", test::small_amc(5));
  dir.write("cmu/09/09_02.amc", test::small_amc(3));  // no ASF of its own: borrows 35.asf
  dir.write("cmu/09/09_03.amc", "1\nnot a bone line\n");
  dir.write("labels.tsv", "# trial\tstyle\n35_01\twalk\n");
  IndexSettings s;
  s.dir = dir.path().string();
  s.labels = dir / "labels.tsv";
  const IndexReport r = index_folder(s);
  const auto t = table(r.manifest);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t.at("cmu/35/35_01.amc").at("skeleton"), "cmu/35/35.asf");
  EXPECT_EQ(t.at("cmu/35/35_01.amc").at("style"), "walk");
  EXPECT_EQ(t.at("cmu/35/35_01.amc").at("frames"), "5");
  EXPECT_EQ(t.at("cmu/35/35_01.amc").at("subject"), "35");
  EXPECT_EQ(t.at("cmu/35/35_01.amc").at("trial"), "01");
  EXPECT_EQ(t.at("cmu/35/35_01.amc").at("dataset"), "CMU");
  EXPECT_EQ(t.at("cmu/09/09_02.amc").at("skeleton"), "cmu/35/35.asf");
  EXPECT_EQ(t.at("cmu/09/09_02.amc").at("subject"), "09");
  EXPECT_EQ(t.at("cmu/09/09_02.amc").at("style"), "unknown");
  EXPECT_NE(t.at("cmu/09/09_02.amc").at("notes").find("no ASF of its own"), std::string::npos);
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_NE(r.skipped[0].find("09_03.amc"), std::string::npos) << r.skipped[0];
  s.dir = dir / "missing";
  EXPECT_THROW(index_folder(s), Error);
}

}  // namespace
}  // namespace motiongen::data
