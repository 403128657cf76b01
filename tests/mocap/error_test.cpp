#include "motiongen/mocap/error.h"

#include <gtest/gtest.h>

namespace motiongen {
namespace {

// what() is "FILE:LINE: reason" with the unknown parts left out.
TEST(Error, WhatLeavesOutTheUnknownParts) {
  EXPECT_STREQ(Error("bad").what(), "bad");
  EXPECT_STREQ(Error("bad", {}, 4).what(), "line 4: bad");
  EXPECT_STREQ(Error("bad", {}, 4, 2).what(), "line 4: bad (column 2)");
  EXPECT_STREQ(Error("bad", {}, 0, 2).what(), "bad (column 2)");
  EXPECT_STREQ(Error("bad", "x.asf", 0, 2).what(), "x.asf: bad (column 2)");
  EXPECT_STREQ(Error("bad", "x.asf", 12).what(), "x.asf:12: bad");
}

TEST(Error, KeepsItsPartsApart) {
  const Error e("no frames", "dir/a.amc", 7, 3);
  EXPECT_EQ(e.reason(), "no frames");
  EXPECT_EQ(e.file(), "dir/a.amc");
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.column(), 3);
  const std::runtime_error& base = e;  // caught as a standard exception too
  EXPECT_STREQ(base.what(), "dir/a.amc:7: no frames (column 3)");
}

TEST(Error, FailThrowsALineWithoutAFile) {
  try {
    fail(9, "bad token", 5);
    FAIL() << "fail() returned";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "");
    EXPECT_EQ(e.line(), 9);
    EXPECT_EQ(e.column(), 5);
    EXPECT_EQ(e.reason(), "bad token");
  }
}

TEST(Error, RethrowWithFileKeepsLineColumnAndReason) {
  try {
    try {
      fail(3, "unknown DOF 'rq'", 11);
    } catch (const Error& e) {
      rethrow_with_file(e, "walk.asf");
    }
    FAIL() << "nothing thrown";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "walk.asf");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 11);
    EXPECT_EQ(e.reason(), "unknown DOF 'rq'");
    EXPECT_STREQ(e.what(), "walk.asf:3: unknown DOF 'rq' (column 11)");
  }
}

}  // namespace
}  // namespace motiongen
