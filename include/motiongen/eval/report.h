// A report as a list of blocks (headings, paragraphs, tables, figures),
// written both as Markdown (report.md) and as a self-contained HTML page
// (index.html) that links the figures beside it.
#pragma once

#include <string>
#include <vector>

namespace motiongen::eval {

class Report {
 public:
  void heading(const std::string& text, int level = 2);
  void paragraph(const std::string& text);
  void code(const std::string& text);
  void bullets(const std::vector<std::string>& items);
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
             const std::string& caption = {});
  void figure(const std::string& path, const std::string& caption);  // path relative to the report

  std::string markdown() const;
  std::string html(const std::string& title) const;

 private:
  struct Block {
    enum Kind { heading, paragraph, code, table, figure, bullets } kind;
    int level = 0;
    std::string text, caption;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
  };
  std::vector<Block> blocks_;
};

// "0.123" style cells; "-" for NaN.
std::string cell(double v, int decimals = 3);
std::string percent(double fraction, int decimals = 1);

}  // namespace motiongen::eval
