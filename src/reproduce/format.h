// Small text helpers shared by the plan, the runner and the report.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace motiongen::reproduce {

// "a,b,c" from {"a", "b", "c"} and ",".
inline std::string join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string joined;
  for (std::size_t i = 0; i < parts.size(); ++i) joined += (i ? separator : "") + parts[i];
  return joined;
}

// A number as printf's %g writes it ("0.5", "12"), as command lines take it.
inline std::string format_g(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace motiongen::reproduce
