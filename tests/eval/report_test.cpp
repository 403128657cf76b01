#include "motiongen/eval/report.h"

#include <gtest/gtest.h>

#include <cmath>

namespace motiongen::eval {
namespace {

TEST(Report, MarkdownAndHtmlCarryTheSameBlocks) {
  Report r;
  r.heading("Title", 1);
  r.paragraph("a < b & c");
  r.table({"model", "value"}, {{"ours", "0.123"}, {"paper", "0.0225 ± 0.0037"}}, "Table 5");
  r.bullets({"one", "two"});
  r.figure("figures/x.png", "Fig. 8");
  r.code("motiongen reproduce --quick");
  const std::string md = r.markdown();
  EXPECT_NE(md.find("# Title\n"), std::string::npos);
  EXPECT_NE(md.find("| model | value |\n|---|---:|\n| ours | 0.123 |\n| paper | 0.0225 ± 0.0037 |\n"),
            std::string::npos);
  EXPECT_NE(md.find("- one\n- two\n"), std::string::npos);
  EXPECT_NE(md.find("![Fig. 8](figures/x.png)"), std::string::npos);
  EXPECT_NE(md.find("```\nmotiongen reproduce --quick\n```"), std::string::npos);
  const std::string html = r.html("t");
  EXPECT_NE(html.find("<h1>Title</h1>"), std::string::npos);
  EXPECT_NE(html.find("<p>a &lt; b &amp; c</p>"), std::string::npos);
  EXPECT_NE(html.find("<caption>Table 5</caption>"), std::string::npos);
  EXPECT_NE(html.find("<td>0.0225 ± 0.0037</td>"), std::string::npos);
  EXPECT_NE(html.find("<li>two</li>"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"figures/x.png\""), std::string::npos);
}

TEST(Report, Cells) {
  EXPECT_EQ(cell(0.12345, 3), "0.123");
  EXPECT_EQ(cell(std::nan(""), 3), "-");
  EXPECT_EQ(percent(0.915), "91.5 %");
  EXPECT_EQ(percent(std::nan("")), "-");
}

}  // namespace
}  // namespace motiongen::eval
