// Line and token scanning shared by the mocap parsers: any mix of LF and CRLF
// line endings, bytes outside UTF-8 accepted, NUL bytes and overlong lines
// rejected with the line number. Numbers are parsed with std::from_chars
// (locale-independent); NaN and infinities are rejected unless asked for.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace motiongen::text {

constexpr std::size_t kMaxLineBytes = 1 << 16;

class LineReader {
 public:
  explicit LineReader(std::string_view data, std::size_t max_line = kMaxLineBytes) : data_(data), max_line_(max_line) {}

  // Next line without its line ending; false at the end of the data.
  // Throws Error (with the line number) on a NUL byte or an overlong line.
  bool next(std::string_view& line);
  int line_number() const { return line_; }  // of the line last returned
  std::size_t remaining_bytes() const { return data_.size() - pos_; }

 private:
  std::string_view data_;
  std::size_t pos_ = 0;
  std::size_t max_line_;
  int line_ = 0;
};

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Splits one line into whitespace-separated tokens.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : line_(line) {}
  bool next(std::string_view& token);
  bool empty_rest();  // only whitespace remains
  // 1-based column of the token last returned.
  int column() const { return static_cast<int>(last_ - line_.data()) + 1; }

 private:
  std::string_view line_;
  std::size_t pos_ = 0;
  const char* last_ = line_.data();
};

std::string_view trim(std::string_view s);

enum class NumberStatus { ok, not_a_number, not_finite, out_of_range };

NumberStatus parse_number(std::string_view token, float& out);
NumberStatus parse_number(std::string_view token, double& out, bool allow_infinite = false);
bool parse_int(std::string_view token, long long& out);

// "not a number", "not a finite number", "out of range" for error messages.
std::string describe(NumberStatus status, std::string_view token);

// Token printed for error messages: truncated, non-printable bytes escaped.
std::string quote(std::string_view token);

// Shortest text that reads back to exactly `value`.
void append_number(std::string& out, float value);
void append_number(std::string& out, double value);

}  // namespace motiongen::text
