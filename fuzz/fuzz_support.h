// Helpers of the fuzz targets. with_header_fixed: the input as a model file whose container header (mocap/container.h)
// has the payload's true size and CRC-32, so that mutations reach the payload parser instead of the checksum test (the
// header's own checks are tests/mocap/container_test.cpp's).
#pragma once

#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "motiongen/mocap/error.h"

inline std::string with_header_fixed(const uint8_t* data, size_t size) {
  constexpr std::size_t kHeader = 16 + 4 + 8 + 4;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (size < kHeader) return bytes;
  const std::uint64_t payload = size - kHeader;
  const auto crc = static_cast<std::uint32_t>(crc32(0L, data + kHeader, static_cast<uInt>(payload)));
  for (int i = 0; i < 8; ++i) bytes[20 + i] = static_cast<char>((payload >> (8 * i)) & 0xff);
  for (int i = 0; i < 4; ++i) bytes[28 + i] = static_cast<char>((crc >> (8 * i)) & 0xff);
  return bytes;
}

// What every reader's Error must be: one line, naming the file.
inline bool one_line_naming(const motiongen::Error& e, const std::string& file) {
  return e.file() == file && std::string(e.what()).find('\n') == std::string::npos;
}
