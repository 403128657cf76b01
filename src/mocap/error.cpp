#include "motiongen/mocap/error.h"

namespace motiongen {
namespace {

std::string format(const std::string& reason, const std::string& file, int line, int column) {
  std::string s;
  if (!file.empty()) s += file;
  if (line > 0) {
    s += (s.empty() ? "line " : ":") + std::to_string(line);
  }
  if (column > 0) return (s.empty() ? s : s + ": ") + reason + " (column " + std::to_string(column) + ")";
  if (!s.empty()) s += ": ";
  return s + reason;
}

}  // namespace

Error::Error(std::string reason, std::string file, int line, int column)
    : std::runtime_error(format(reason, file, line, column)),
      reason_(std::move(reason)),
      file_(std::move(file)),
      line_(line),
      column_(column) {}

void fail(int line, const std::string& reason, int column) { throw Error(reason, {}, line, column); }

void rethrow_with_file(const Error& e, const std::string& file) { throw Error(e.reason(), file, e.line(), e.column()); }

}  // namespace motiongen
