// Facts about a data file that manifests record.
#pragma once

#include <string>

namespace motiongen::data {

std::string sha256_hex(const std::string& data);
std::string line_endings(const std::string& data);  // "CRLF", "LF" or "mixed"

}  // namespace motiongen::data
