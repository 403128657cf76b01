#include "cli/output.h"

#include <unistd.h>

#include <climits>
#include <iostream>

namespace motiongen::cli {

bool stderr_is_terminal() { return ::isatty(2) == 1; }

void print_error(const std::string& what, const std::string& suffix) {
  std::string line = what;
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  while (!line.empty() && line.back() == ' ') line.pop_back();
  std::cerr << "motiongen: error: " << line << suffix << "\n";
}

std::string executable_path() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return {};
  buf[n] = '\0';
  return buf;
}

}  // namespace motiongen::cli
