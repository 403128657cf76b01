// Model-file helpers for tests.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <string>

namespace motiongen::test {

// `file` (a container: magic 16 | version u32 | size u64 | CRC-32 u32 |
// payload) with its version field set to `version` and the CRC recomputed,
// so that only the version is wrong.
inline std::string with_container_version(std::string file, std::uint32_t version) {
  for (int i = 0; i < 4; ++i) file[16 + static_cast<std::size_t>(i)] = static_cast<char>((version >> (8 * i)) & 0xff);
  const uLong c = crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(file.data() + 32),
                        static_cast<uInt>(file.size() - 32));
  for (int i = 0; i < 4; ++i) file[28 + static_cast<std::size_t>(i)] = static_cast<char>((c >> (8 * i)) & 0xff);
  return file;
}

}  // namespace motiongen::test
