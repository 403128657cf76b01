// Helpers for building small test inputs line by line (1-based line numbers).
#pragma once

#include <string>
#include <vector>

namespace motiongen::test {

using Lines = std::vector<std::string>;

inline std::string join(const Lines& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}
// Line `n` (1-based) replaced.
inline Lines with(Lines l, int n, const std::string& text) {
  l[static_cast<std::size_t>(n - 1)] = text;
  return l;
}
// `text` inserted so that it becomes line `n`.
inline Lines inserted(Lines l, int n, const std::string& text) {
  l.insert(l.begin() + (n - 1), text);
  return l;
}
// Lines `from`..`to` (inclusive) removed.
inline Lines erased(Lines l, int from, int to) {
  l.erase(l.begin() + (from - 1), l.begin() + to);
  return l;
}

struct BadInput {
  const char* name;
  std::string text;
  int line;             // expected Error::line() (0: no line)
  const char* message;  // expected substring of Error::reason()
};

}  // namespace motiongen::test
