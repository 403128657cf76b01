// The one error type of motiongen: a reason plus, where it applies, the file,
// the 1-based line and column. what() reads "FILE:LINE: reason" (":LINE" and
// "FILE:" are left out where unknown), the form the CLI prints after
// "motiongen: error: ".
#pragma once

#include <stdexcept>
#include <string>

namespace motiongen {

class Error : public std::runtime_error {
 public:
  explicit Error(std::string reason, std::string file = {}, int line = 0, int column = 0);

  const std::string& reason() const { return reason_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }      // 0 when no line applies
  int column() const { return column_; }  // 0 when unknown

 private:
  std::string reason_;
  std::string file_;
  int line_;
  int column_;
};

// A parse error at `line` (and optionally `column`) of the text being parsed;
// the file name is attached by the caller that knows it (see with_file).
[[noreturn]] void fail(int line, const std::string& reason, int column = 0);

// Re-throws `e` with `file` attached (keeps line, column and reason).
[[noreturn]] void rethrow_with_file(const Error& e, const std::string& file);

}  // namespace motiongen
