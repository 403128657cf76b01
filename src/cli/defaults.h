// Library defaults as the options' help texts show them, so that a help text
// never repeats a number the library holds.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace motiongen::cli {

// "(default " + number_text(v) + ")": %g, and below 0.01 the shortest
// exact mantissa with a plain exponent ("1e-3", "3e-4").
inline std::string number_text(double value) {
  char text[40];
  if (value == 0 || std::fabs(value) >= 0.01) {
    std::snprintf(text, sizeof text, "%g", value);
    return text;
  }
  for (int digits = 0; digits < 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*e", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  std::string out = text;
  const std::size_t e = out.find('e');
  std::string exponent = out.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent = exponent.substr(exponent.find_first_not_of("+-0"));
  return out.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

// The names generator::preset_from_name takes (--arch).
inline const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names = {"paper", "residual", "dct"};
  return names;
}

// "10,30,60,120": the form list options take.
inline std::string number_list_text(const std::vector<int>& values) {
  std::string text;
  for (int v : values) text += (text.empty() ? "" : ",") + std::to_string(v);
  return text;
}

}  // namespace motiongen::cli
