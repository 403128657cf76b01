#include "motiongen/mocap/manifest.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "mocap/temp_dir.h"
#include "motiongen/mocap/error.h"
#include "support/test_data.h"

namespace motiongen {
namespace {

// Columns in a different order than the shared MANIFEST.tsv, one unknown.
const std::string kManifest =
    "skeleton\tpath\tframes\tfps\tstyle\tsubject\ttrial\tdataset\tvalues_per_frame\tnotes\n"
    "a/a.asf\ta/a_01.amc\t240\t120\twalk\ta\t01\tTEST\t62\tfirst\n"
    "\n"
    "\ta/a.asf\t\t\tskeleton (ASF)\ta\t\tTEST\t\t\n"
    "\tb/b_1.txt\t577\tunknown (loaders subsample x2)\trun\tb\t1\tPRED\t117\n";

TEST(Manifest, ReadsColumnsByHeaderName) {
  const test::TempDir dir;
  const Manifest m = load_manifest(dir.write("MANIFEST.tsv", kManifest));
  EXPECT_EQ(m.root, dir.path().string());
  ASSERT_EQ(m.rows.size(), 3u);  // the blank line is skipped
  const ManifestRow& r = m.rows[0];
  EXPECT_EQ(r.path, "a/a_01.amc");
  EXPECT_EQ(r.dataset, "TEST");
  EXPECT_EQ(r.subject, "a");
  EXPECT_EQ(r.trial, "01");
  EXPECT_EQ(r.style, "walk");
  EXPECT_EQ(r.skeleton, "a/a.asf");
  EXPECT_EQ(r.frames, 240);
  EXPECT_EQ(r.fps, 120.0);
  EXPECT_EQ(r.values_per_frame, 62);
  // Empty cells leave the numbers unset; an fps note is not a number.
  EXPECT_FALSE(m.rows[1].frames.has_value());
  EXPECT_FALSE(m.rows[1].fps.has_value());
  EXPECT_EQ(m.rows[1].skeleton, "");
  EXPECT_EQ(m.rows[2].frames, 577);
  EXPECT_FALSE(m.rows[2].fps.has_value());
  // A row shorter than the header: the missing cells are empty.
  EXPECT_EQ(m.rows[2].values_per_frame, 117);
  EXPECT_EQ(m.find("b/b_1.txt"), &m.rows[2]);
  EXPECT_EQ(m.find("b/b_2.txt"), nullptr);
}

TEST(Manifest, FindsAFileByAnyPathAlsoThroughALinkedDataFolder) {
  const test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "data" / "a");
  dir.write("data/a/a_01.amc", "");
  // The manifest's folder holds a link to the data: the files' paths as the
  // user gives them go through the link.
  std::filesystem::create_directories(dir.path() / "work");
  std::filesystem::create_directory_symlink(dir.path() / "data" / "a", dir.path() / "work" / "a");
  const Manifest m = load_manifest(dir.write("work/MANIFEST.tsv", kManifest));
  const ManifestRow* row = m.find_file((dir.path() / "work" / "a" / "a_01.amc").string());
  ASSERT_TRUE(row);
  EXPECT_EQ(row->style, "walk");
  EXPECT_EQ(m.find_file((dir.path() / "work" / "a" / "." / "a_01.amc").string()), row);
  EXPECT_FALSE(m.find_file((dir.path() / "work" / "a" / "a_02.amc").string()));
}

TEST(Manifest, OnlyThePathColumnIsRequired) {
  const test::TempDir dir;
  const Manifest m = load_manifest(dir.write("m.tsv", "path\nx.amc\r\ny.bvh"));
  ASSERT_EQ(m.rows.size(), 2u);
  EXPECT_EQ(m.rows[0].path, "x.amc");
  EXPECT_EQ(m.rows[1].path, "y.bvh");
  EXPECT_EQ(m.rows[1].dataset, "");
}

TEST(Manifest, MalformedManifestsNameFileAndLine) {
  const test::TempDir dir;
  struct Case {
    const char* name;
    std::string text;
    int line;
    const char* reason;
  };
  const std::vector<Case> cases = {
      {"empty", "", 0, "empty manifest"},
      {"no path column", "file\tframes\nx.amc\t3\n", 1, "manifest header has no 'path' column"},
      {"row without path", "path\tframes\nx.amc\t3\n\t4\n", 3, "row without a path"},
      {"frames not an integer", "path\tframes\nx.amc\t3\ny.amc\t3.5\n", 3, "frames '3.5' is not an integer"},
      {"values not an integer", "path\tvalues_per_frame\n\nx.amc\tmany\n", 3,
       "values_per_frame 'many' is not an integer"},
      {"values beyond an int", "path\tvalues_per_frame\nx.amc\t4294967358\n", 2,
       "values_per_frame '4294967358' is not an integer"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = dir.write("MANIFEST.tsv", c.text);
    try {
      load_manifest(path);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_EQ(e.reason(), c.reason);
    }
  }
  EXPECT_THROW(load_manifest(dir / "missing.tsv"), Error);
}

TEST(Manifest, SharedManifestListsThe288AsfAndAmcFiles) {
  MOTIONGEN_REQUIRE_DATA();
  EXPECT_EQ(test::rows_with_extension("asf").size() + test::rows_with_extension("amc").size(), 288u);
}

TEST(Manifest, SharedManifestRowsOfEachKind) {
  MOTIONGEN_REQUIRE_DATA();
  const Manifest& m = test::manifest();
  EXPECT_EQ(m.root, test::data_dir());
  // The values below are the cells of these rows in MANIFEST.tsv.
  const ManifestRow* asf = m.find("cmu/01/01.asf");
  ASSERT_NE(asf, nullptr);
  EXPECT_EQ(asf->dataset, "CMU");
  EXPECT_EQ(asf->style, "skeleton (ASF)");
  EXPECT_FALSE(asf->frames.has_value());
  const ManifestRow* amc = m.find("cmu/01/01_01.amc");
  ASSERT_NE(amc, nullptr);
  EXPECT_EQ(amc->skeleton, "cmu/01/01.asf");
  EXPECT_EQ(amc->frames, 2751);
  EXPECT_EQ(amc->fps, 120.0);
  EXPECT_EQ(amc->values_per_frame, 62);
  const ManifestRow* txt = m.find("prediction/cmu_mocap/test/running/running_1.txt");
  ASSERT_NE(txt, nullptr);
  EXPECT_EQ(txt->frames, 163);
  EXPECT_FALSE(txt->fps.has_value());  // "unknown (loaders subsample x2)"
  EXPECT_EQ(txt->values_per_frame, 117);
}

}  // namespace
}  // namespace motiongen
