#include "motiongen/mocap/expmap_txt.h"

#include <gtest/gtest.h>

#include "mocap/temp_dir.h"
#include "motiongen/mocap/error.h"
#include "support/test_data.h"

namespace motiongen {
namespace {

const std::string kRows = "0,1,2\n10,11,12\n20,21,22\n30,31,32\n40,41,42\n";

TEST(ExpmapTxt, KeepsEveryKthRowFromTheFirst) {
  const ExpmapSequence every = parse_expmap_txt(kRows, 1);
  EXPECT_EQ(every.frames, 5);
  EXPECT_EQ(every.values, 3);
  ASSERT_EQ(every.data.size(), 15u);
  EXPECT_DOUBLE_EQ(every.row(4)[2], 42.0);
  const ExpmapSequence half = parse_expmap_txt(kRows);  // the reference loaders' step of 2
  EXPECT_EQ(half.frames, 3);
  EXPECT_DOUBLE_EQ(half.row(0)[0], 0.0);
  EXPECT_DOUBLE_EQ(half.row(1)[1], 21.0);
  EXPECT_DOUBLE_EQ(half.row(2)[2], 42.0);
  const ExpmapSequence third = parse_expmap_txt(kRows, 3);
  EXPECT_EQ(third.frames, 2);
  EXPECT_DOUBLE_EQ(third.row(1)[0], 30.0);
}

TEST(ExpmapTxt, TrailingCommasSpacesCrlfAndBlankLines) {
  const ExpmapSequence s = parse_expmap_txt("1.5, -2e-3 ,3,\r\n\n  \n4,5,6\r\n", 1);
  EXPECT_EQ(s.frames, 2);
  EXPECT_EQ(s.values, 3);
  EXPECT_DOUBLE_EQ(s.row(0)[1], -2e-3);
  EXPECT_DOUBLE_EQ(s.row(1)[2], 6.0);
  // Blank lines are not rows: the step counts rows with values.
  EXPECT_EQ(parse_expmap_txt("1\n\n2\n\n3\n", 2).frames, 2);
}

TEST(ExpmapTxt, MalformedTextNamesTheLine) {
  struct Case {
    const char* name;
    std::string text;
    int keep;
    int line;
    const char* reason;
  };
  const std::vector<Case> cases = {
      {"empty", "", 2, 0, "empty file: no frames"},
      {"only blank lines", "\n \n", 1, 0, "empty file: no frames"},
      {"not a number", "1,2,3\n4,x,6\n", 1, 2, "value 2: 'x' is not a number"},
      {"empty cell", "1,,3\n", 1, 1, "value 2: "},
      {"short row", "1,2,3\n\n4,5\n", 1, 3, "row has 2 values; the first row has 3"},
      {"long row", "1,2\n3,4,5\n", 1, 2, "row has 3 values; the first row has 2"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    try {
      parse_expmap_txt(c.text, c.keep);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_EQ(e.reason().rfind(c.reason, 0), 0u) << e.what();
    }
  }
  // Rows skipped by the step are not read.
  EXPECT_EQ(parse_expmap_txt("1,2\nnot read\n3,4\n").frames, 2);
  EXPECT_THROW(parse_expmap_txt(kRows, 0), Error);
}

TEST(ExpmapTxt, LoadAttachesTheFileName) {
  const test::TempDir dir;
  EXPECT_EQ(load_expmap_txt(dir.write("ok.txt", kRows), 1).frames, 5);
  const std::string bad = dir.write("bad.txt", "1,2\n3,4\n5,6,7\n");
  try {
    load_expmap_txt(bad, 1);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_EQ(e.line(), 3);
  }
  EXPECT_THROW(load_expmap_txt(dir / "missing.txt"), Error);
}

TEST(ExpmapTxt, SharedBenchmarkFileHasItsManifestRowsAnd117Values) {
  MOTIONGEN_REQUIRE_DATA();
  const char* path = "prediction/cmu_mocap/test/running/running_1.txt";
  const ManifestRow* row = test::manifest().find(path);
  ASSERT_NE(row, nullptr);
  const ExpmapSequence all = load_expmap_txt(test::data_path(path), 1);
  EXPECT_EQ(all.frames, row->frames.value_or(-1));
  EXPECT_EQ(all.values, row->values_per_frame.value_or(-1));
  EXPECT_EQ(all.values, 117);
  const ExpmapSequence half = load_expmap_txt(test::data_path(path));
  EXPECT_EQ(half.frames, (all.frames + 1) / 2);
  for (int f = 0; f < half.frames; ++f)
    for (int k = 0; k < half.values; ++k) ASSERT_EQ(half.row(f)[k], all.row(2 * f)[k]) << f << " " << k;
}

}  // namespace
}  // namespace motiongen
