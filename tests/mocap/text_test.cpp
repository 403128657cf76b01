#include "motiongen/mocap/text.h"

#include <gtest/gtest.h>

#include <cmath>

#include "motiongen/mocap/error.h"

namespace motiongen::text {
namespace {

TEST(Text, LineReaderHandlesLfCrlfMixedAndNoFinalNewline) {
  LineReader r("a\r\nb\nc\r\n\nd");
  std::string_view l;
  std::vector<std::string> got;
  while (r.next(l)) got.emplace_back(l);
  EXPECT_EQ(got, (std::vector<std::string>{"a", "b", "c", "", "d"}));
  EXPECT_EQ(r.line_number(), 5);
}

TEST(Text, LineReaderRejectsNulAndOverlongLinesWithTheLine) {
  LineReader r(std::string_view("ok\nbad\0x\n", 9));
  std::string_view l;
  ASSERT_TRUE(r.next(l));
  try {
    r.next(l);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 2);
  }
  const std::string overlong(100, 'x');  // outlives the reader, which only views it
  LineReader o(overlong, 50);
  EXPECT_THROW(o.next(l), Error);
}

TEST(Text, Numbers) {
  float f = 0;
  EXPECT_EQ(parse_number("7.62852e-016", f), NumberStatus::ok);
  EXPECT_FLOAT_EQ(f, 7.62852e-16f);
  EXPECT_EQ(parse_number("+1.5", f), NumberStatus::ok);
  EXPECT_FLOAT_EQ(f, 1.5f);
  EXPECT_EQ(parse_number("1.5x", f), NumberStatus::not_a_number);
  EXPECT_EQ(parse_number("", f), NumberStatus::not_a_number);
  EXPECT_EQ(parse_number("nan", f), NumberStatus::not_finite);
  EXPECT_EQ(parse_number("-inf", f), NumberStatus::not_finite);
  EXPECT_EQ(parse_number("1e60", f), NumberStatus::out_of_range);
  double d = 0;
  EXPECT_EQ(parse_number("-inf", d, true), NumberStatus::ok);
  EXPECT_TRUE(std::isinf(d));
  long long n = 0;
  EXPECT_TRUE(parse_int("42", n));
  EXPECT_FALSE(parse_int("4.2", n));
}

TEST(Text, ShortestNumbersReadBackExactly) {
  for (float v : {0.1f, -3.22404e-15f, 17.8934f, 1e-30f, 123456.789f}) {
    std::string s;
    append_number(s, v);
    float back = 0;
    ASSERT_EQ(parse_number(s, back), NumberStatus::ok) << s;
    EXPECT_EQ(back, v) << s;
  }
}

TEST(Text, ErrorFormat) {
  EXPECT_STREQ(Error("bad", "a.amc", 3).what(), "a.amc:3: bad");
  EXPECT_STREQ(Error("bad", "a.amc").what(), "a.amc: bad");
  EXPECT_STREQ(Error("bad", "a.amc", 3, 7).what(), "a.amc:3: bad (column 7)");
  EXPECT_EQ(quote(std::string_view("a\xfc", 2)), "'a\\xfc'");
}

}  // namespace
}  // namespace motiongen::text
