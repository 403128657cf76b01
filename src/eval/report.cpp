#include "motiongen/eval/report.h"

#include <cmath>
#include <cstdio>

namespace motiongen::eval {

void Report::heading(const std::string& text, int level) {
  blocks_.push_back({Block::heading, level, text, {}, {}, {}});
}
void Report::paragraph(const std::string& text) { blocks_.push_back({Block::paragraph, 0, text, {}, {}, {}}); }
void Report::code(const std::string& text) { blocks_.push_back({Block::code, 0, text, {}, {}, {}}); }
void Report::bullets(const std::vector<std::string>& items) {
  blocks_.push_back({Block::bullets, 0, {}, {}, {}, {items}});
}
void Report::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                   const std::string& caption) {
  blocks_.push_back({Block::table, 0, {}, caption, header, rows});
}
void Report::figure(const std::string& path, const std::string& caption) {
  blocks_.push_back({Block::figure, 0, path, caption, {}, {}});
}

std::string Report::markdown() const {
  std::string out;
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::heading:
        out += std::string(static_cast<std::size_t>(b.level), '#') + " " + b.text + "\n\n";
        break;
      case Block::paragraph:
        out += b.text + "\n\n";
        break;
      case Block::code:
        out += "```\n" + b.text + "\n```\n\n";
        break;
      case Block::table: {
        if (!b.caption.empty()) out += "*" + b.caption + "*\n\n";
        auto line = [&](const std::vector<std::string>& cells) {
          out += "|";
          for (const auto& c : cells) out += " " + c + " |";
          out += "\n";
        };
        line(b.header);
        out += "|";
        for (std::size_t i = 0; i < b.header.size(); ++i) out += i == 0 ? "---|" : "---:|";
        out += "\n";
        for (const auto& r : b.rows) line(r);
        out += "\n";
        break;
      }
      case Block::bullets:
        for (const auto& i : b.rows[0]) out += "- " + i + "\n";
        out += "\n";
        break;
      case Block::figure:
        out += "![" + b.caption + "](" + b.text + ")\n\n*" + b.caption + "*\n\n";
        break;
    }
  }
  return out;
}

namespace {
std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}
}  // namespace

std::string Report::html(const std::string& title) const {
  std::string out =
      "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>" + esc(title) +
      "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;line-height:1.4}"
      "table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #bbb;padding:3px "
      "8px;text-align:right}"
      "td:first-child,th:first-child{text-align:left}th{background:#eee}img{max-width:100%}"
      "pre{background:#f4f4f4;padding:0.6em;overflow-x:auto}figcaption{font-style:italic;margin-bottom:1.5em}</style>"
      "</head><body>\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::heading: {
        const std::string h = "h" + std::to_string(b.level);
        out += "<" + h + ">" + esc(b.text) + "</" + h + ">\n";
        break;
      }
      case Block::paragraph:
        out += "<p>" + esc(b.text) + "</p>\n";
        break;
      case Block::code:
        out += "<pre>" + esc(b.text) + "</pre>\n";
        break;
      case Block::table: {
        out += "<table>";
        if (!b.caption.empty()) out += "<caption>" + esc(b.caption) + "</caption>";
        out += "<tr>";
        for (const auto& c : b.header) out += "<th>" + esc(c) + "</th>";
        out += "</tr>\n";
        for (const auto& r : b.rows) {
          out += "<tr>";
          for (const auto& c : r) out += "<td>" + esc(c) + "</td>";
          out += "</tr>\n";
        }
        out += "</table>\n";
        break;
      }
      case Block::bullets:
        out += "<ul>";
        for (const auto& i : b.rows[0]) out += "<li>" + esc(i) + "</li>";
        out += "</ul>\n";
        break;
      case Block::figure:
        out += "<figure><img src=\"" + esc(b.text) + "\" alt=\"" + esc(b.caption) + "\"><figcaption>" + esc(b.caption) +
               "</figcaption></figure>\n";
        break;
    }
  }
  return out + "</body></html>\n";
}

std::string cell(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string percent(double f, int decimals) { return std::isfinite(f) ? cell(100 * f, decimals) + " %" : "-"; }

}  // namespace motiongen::eval
