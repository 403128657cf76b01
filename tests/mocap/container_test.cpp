#include "motiongen/mocap/container.h"

#include <gtest/gtest.h>

#include "mocap/temp_dir.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"

namespace motiongen {
namespace {

const ContainerKind kKind{"MOTIONGEN-TEST\n\0", 3, "test model"};
constexpr std::size_t kHeader = 16 + 4 + 8 + 4;

std::uint64_t little_endian(const std::string& bytes, std::size_t at, int count) {
  std::uint64_t v = 0;
  for (int i = 0; i < count; ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)])) << (8 * i);
  return v;
}

// The reason of the Error read_container throws for `path`; the error must name the file.
std::string read_error(const std::string& path, const ContainerKind& kind = kKind) {
  try {
    read_container(path, kind);
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), path);
    return e.reason();
  }
  ADD_FAILURE() << "no error reading " << path;
  return {};
}

TEST(Container, HeaderLayoutIsMagicVersionSizeAndCrc32) {
  const test::TempDir dir;
  write_container(dir / "m.bin", kKind, "123456789");
  const std::string bytes = read_file(dir / "m.bin");
  ASSERT_EQ(bytes.size(), kHeader + 9);
  EXPECT_EQ(bytes.substr(0, 16), std::string("MOTIONGEN-TEST\n\0", 16));
  EXPECT_EQ(little_endian(bytes, 16, 4), 3u);
  EXPECT_EQ(little_endian(bytes, 20, 8), 9u);
  EXPECT_EQ(little_endian(bytes, 28, 4), 0xCBF43926u);  // the CRC-32 check value of "123456789"
  EXPECT_EQ(bytes.substr(kHeader), "123456789");
}

TEST(Container, RoundTripGivesThePayloadAndVersion) {
  const test::TempDir dir;
  const std::string payload("\0binary\xff payload\n", 17);
  write_container(dir / "m.bin", kKind, payload);
  std::uint32_t version = 0;
  EXPECT_EQ(read_container(dir / "m.bin", kKind, &version), payload);
  EXPECT_EQ(version, 3u);
  write_container(dir / "empty.bin", kKind, "");
  EXPECT_EQ(read_container(dir / "empty.bin", kKind), "");
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"empty.bin", "m.bin"}));  // no temporaries left
}

TEST(Container, OlderVersionsAreRead) {
  const test::TempDir dir;
  const ContainerKind older{kKind.magic, 1, kKind.what};
  write_container(dir / "m.bin", older, "v1");
  std::uint32_t version = 0;
  EXPECT_EQ(read_container(dir / "m.bin", kKind, &version), "v1");
  EXPECT_EQ(version, 1u);
}

TEST(Container, BadFilesGiveErrorsNamingTheFile) {
  const test::TempDir dir;
  write_container(dir / "good.bin", kKind, "some payload");
  const std::string good = read_file(dir / "good.bin");

  EXPECT_EQ(read_error(dir.write("short.bin", "MOTION")), "not a motiongen test model (wrong magic number)");
  const ContainerKind other{"MOTIONGEN-OTHER\0", 3, "other model"};
  EXPECT_EQ(read_error(dir / "good.bin", other), "not a motiongen other model (wrong magic number)");
  EXPECT_EQ(read_error(dir.write("header.bin", good.substr(0, 20))), "truncated test model header");

  const ContainerKind newer{kKind.magic, 4, kKind.what};
  write_container(dir / "newer.bin", newer, "x");
  EXPECT_EQ(read_error(dir / "newer.bin"), "test model version 4 is not supported by this motiongen (reads up to 3)");
  std::string zero = good;
  zero[16] = 0;
  EXPECT_EQ(read_error(dir.write("zero.bin", zero)),
            "test model version 0 is not supported by this motiongen (reads up to 3)");

  EXPECT_EQ(read_error(dir.write("cut.bin", good.substr(0, good.size() - 2))),
            "test model is truncated or has trailing bytes: payload of 12 bytes expected, 10 found");
  EXPECT_EQ(read_error(dir.write("long.bin", good + "!")),
            "test model is truncated or has trailing bytes: payload of 12 bytes expected, 13 found");
  std::string flipped = good;
  flipped[kHeader + 3] ^= 0x20;
  EXPECT_EQ(read_error(dir.write("flipped.bin", flipped)), "test model checksum mismatch: the file is corrupt");

  try {
    read_container(dir / "missing.bin", kKind);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), dir / "missing.bin");
  }
}

}  // namespace
}  // namespace motiongen
