#include "motiongen/mocap/container.h"

#include <zlib.h>

#include <cstring>
#include <fstream>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"

namespace motiongen {

namespace {

constexpr std::size_t kMagic = 16;
constexpr std::size_t kHeader = kMagic + 4 + 8 + 4;

void put_le(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}

std::uint64_t get_le(const std::string& in, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(in[at + static_cast<std::size_t>(i)])) << (8 * i);
  return v;
}

std::uint32_t crc(const std::string& data, std::size_t from) {
  uLong c = crc32(0L, Z_NULL, 0);
  std::size_t pos = from;
  while (pos < data.size()) {
    const std::size_t chunk = std::min<std::size_t>(data.size() - pos, 1u << 30);
    c = crc32(c, reinterpret_cast<const Bytef*>(data.data() + pos), static_cast<uInt>(chunk));
    pos += chunk;
  }
  return static_cast<std::uint32_t>(c);
}

}  // namespace

std::string container_bytes(const ContainerKind& kind, const std::string& payload) {
  std::string out(kind.magic, kMagic);
  put_le(out, kind.version, 4);
  put_le(out, payload.size(), 8);
  put_le(out, crc(payload, 0), 4);
  out += payload;
  return out;
}

void write_container(const std::string& path, const ContainerKind& kind, const std::string& payload) {
  write_file_atomic(path, container_bytes(kind, payload));
}

bool has_magic(const std::string& path, const ContainerKind& kind) {
  std::ifstream in(path, std::ios::binary);
  char head[kMagic] = {};
  return in.read(head, kMagic) && std::memcmp(head, kind.magic, kMagic) == 0;
}

std::string read_container(const std::string& path, const ContainerKind& kind, std::uint32_t* version) {
  return parse_container(read_file(path), path, kind, version);
}

std::string parse_container(const std::string& data, const std::string& path, const ContainerKind& kind,
                            std::uint32_t* version) {
  if (data.size() < kMagic || std::memcmp(data.data(), kind.magic, kMagic) != 0)
    throw Error(std::string("not a motiongen ") + kind.what + " (wrong magic number)", path);
  if (data.size() < kHeader) throw Error(std::string("truncated ") + kind.what + " header", path);
  const auto v = static_cast<std::uint32_t>(get_le(data, kMagic, 4));
  if (v == 0 || v > kind.version)
    throw Error(std::string(kind.what) + " version " + std::to_string(v) +
                    " is not supported by this motiongen (reads up to " + std::to_string(kind.version) + ")",
                path);
  const std::uint64_t size = get_le(data, kMagic + 4, 8);
  if (data.size() - kHeader != size)
    throw Error(std::string(kind.what) + " is truncated or has trailing bytes: payload of " + std::to_string(size) +
                    " bytes expected, " + std::to_string(data.size() - kHeader) + " found",
                path);
  const auto want = static_cast<std::uint32_t>(get_le(data, kMagic + 12, 4));
  if (crc(data, kHeader) != want) throw Error(std::string(kind.what) + " checksum mismatch: the file is corrupt", path);
  if (version) *version = v;
  return data.substr(kHeader);
}

}  // namespace motiongen
