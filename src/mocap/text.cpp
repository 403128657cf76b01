#include "motiongen/mocap/text.h"

#include <charconv>
#include <cmath>
#include <cstring>

#include "motiongen/mocap/error.h"

namespace motiongen::text {

bool LineReader::next(std::string_view& line) {
  if (pos_ >= data_.size()) return false;
  const char* begin = data_.data() + pos_;
  const std::size_t remaining = data_.size() - pos_;
  const void* nl = std::memchr(begin, '\n', remaining);
  std::size_t len = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - begin) : remaining;
  pos_ += nl ? len + 1 : len;
  ++line_;
  if (len > 0 && begin[len - 1] == '\r') --len;
  if (len > max_line_) {
    fail(line_, "line is longer than " + std::to_string(max_line_) + " bytes");
  }
  if (std::memchr(begin, '\0', len) != nullptr) {
    fail(line_, "binary data (NUL byte) in a text file");
  }
  line = std::string_view(begin, len);
  return true;
}

bool Tokens::next(std::string_view& token) {
  const std::size_t n = line_.size();
  while (pos_ < n && is_space(line_[pos_])) ++pos_;
  if (pos_ >= n) return false;
  const std::size_t start = pos_;
  while (pos_ < n && !is_space(line_[pos_])) ++pos_;
  token = line_.substr(start, pos_ - start);
  last_ = line_.data() + start;
  return true;
}

bool Tokens::empty_rest() {
  while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
  return pos_ >= line_.size();
}

std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return s.substr(b, e - b);
}

namespace {

template <typename T>
NumberStatus parse_floating(std::string_view token, T& out, bool allow_infinite) {
  const char* b = token.data();
  const char* e = b + token.size();
  if (b != e && *b == '+') ++b;
  if (b == e) return NumberStatus::not_a_number;
  // from_chars also takes "nan", "inf" and "infinity"; classify them.
  const auto r = std::from_chars(b, e, out);
  if (r.ptr != e) return NumberStatus::not_a_number;
  if (r.ec == std::errc::result_out_of_range) return NumberStatus::out_of_range;
  if (r.ec != std::errc()) return NumberStatus::not_a_number;
  if (std::isnan(out)) return NumberStatus::not_finite;
  if (std::isinf(out) && !allow_infinite) return NumberStatus::not_finite;
  return NumberStatus::ok;
}

}  // namespace

NumberStatus parse_number(std::string_view token, float& out) { return parse_floating(token, out, false); }

NumberStatus parse_number(std::string_view token, double& out, bool allow_infinite) {
  return parse_floating(token, out, allow_infinite);
}

bool parse_int(std::string_view token, long long& out) {
  const char* b = token.data();
  const char* e = b + token.size();
  if (b != e && *b == '+') ++b;
  if (b == e) return false;
  const auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e;
}

std::string quote(std::string_view token) {
  std::string s = "'";
  std::size_t n = 0;
  for (unsigned char c : token) {
    if (++n > 40) {
      s += "...";
      break;
    }
    if (c >= 0x20 && c < 0x7f) {
      s += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      s += "\\x";
      s += hex[c >> 4];
      s += hex[c & 15];
    }
  }
  return s + "'";
}

std::string describe(NumberStatus status, std::string_view token) {
  switch (status) {
    case NumberStatus::not_a_number:
      return quote(token) + " is not a number";
    case NumberStatus::not_finite:
      return quote(token) + " is not a finite number";
    case NumberStatus::out_of_range:
      return quote(token) + " is out of range";
    case NumberStatus::ok:
      break;
  }
  return quote(token);
}

void append_number(std::string& out, float value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}

void append_number(std::string& out, double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}

}  // namespace motiongen::text
