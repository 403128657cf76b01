// A versioned, checksummed binary container for model files:
//   magic (16 bytes, e.g. "MOTIONGEN-DISC\n\0") | version u32 | payload bytes u64 | CRC-32 u32 | payload
// (little-endian). Written atomically; reading reports a wrong magic, a newer
// version, truncation and checksum mismatches as Errors naming the file.
#pragma once

#include <cstdint>
#include <string>

namespace motiongen {

struct ContainerKind {
  const char* magic;      // exactly 16 bytes with its terminator padding
  std::uint32_t version;  // newest version this build reads and writes
  const char* what;       // "discriminator model", for messages
};

void write_container(const std::string& path, const ContainerKind& kind, const std::string& payload);
// The bytes write_container writes (a container held inside another file).
std::string container_bytes(const ContainerKind& kind, const std::string& payload);
// Whether the file at `path` starts with kind's magic (false when it cannot be read).
bool has_magic(const std::string& path, const ContainerKind& kind);
// Returns the payload; *version receives the file's version (<= kind.version).
std::string read_container(const std::string& path, const ContainerKind& kind, std::uint32_t* version = nullptr);
// The same on a file's bytes already in memory; path names it in errors.
std::string parse_container(const std::string& data, const std::string& path, const ContainerKind& kind,
                            std::uint32_t* version = nullptr);

}  // namespace motiongen
