// Output conventions shared by the executable and the torch module.
#pragma once

#include <string>

namespace motiongen::cli {

// "motiongen: error: WHAT" on stderr, as one line (newlines folded).
void print_error(const std::string& what, const std::string& suffix = {});

// True when stderr is a terminal (progress output only then).
bool stderr_is_terminal();

// This executable's path (/proc/self/exe); "" when it cannot be read.
std::string executable_path();

}  // namespace motiongen::cli
