#include "motiongen/mocap/io.h"

#include <gtest/gtest.h>

#include "mocap/temp_dir.h"
#include "motiongen/mocap/error.h"

namespace motiongen {
namespace {

TEST(Io, ReadFileReturnsEveryByte) {
  const test::TempDir dir;
  const std::string bytes("a\0b\r\n\xff", 6);
  EXPECT_EQ(read_file(dir.write("x.bin", bytes)), bytes);
  EXPECT_EQ(read_file(dir.write("empty", "")), "");
}

TEST(Io, ReadFileErrorsNameTheFile) {
  const test::TempDir dir;
  try {
    read_file(dir / "missing.amc");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), dir / "missing.amc");
    EXPECT_EQ(e.reason(), "cannot open: No such file or directory");
  }
  try {
    read_file(dir.path().string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), dir.path().string());
    EXPECT_EQ(e.reason(), "is a directory, not a file");
  }
}

TEST(Io, WriteFilesAtomicWritesAllAndLeavesNoTemporaries) {
  const test::TempDir dir;
  dir.write("b.txt", "old");
  write_files_atomic({{dir / "a.txt", "first"}, {dir / "b.txt", "second"}});
  EXPECT_EQ(read_file(dir / "a.txt"), "first");
  EXPECT_EQ(read_file(dir / "b.txt"), "second");  // replaced
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"a.txt", "b.txt"}));
  write_file_atomic(dir / "a.txt", "");
  EXPECT_EQ(read_file(dir / "a.txt"), "");
}

TEST(Io, WriteFilesAtomicTouchesNothingWhenOneFileCannotBeWritten) {
  const test::TempDir dir;
  dir.write("a.txt", "old");
  const std::string bad = dir / "no/such/folder/b.txt";
  try {
    write_files_atomic({{dir / "a.txt", "new"}, {bad, "x"}});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_EQ(e.reason(), "cannot write: No such file or directory");
  }
  EXPECT_EQ(read_file(dir / "a.txt"), "old");
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"a.txt"}));  // a.txt's temporary removed
}

// What a writer killed before its rename leaves beside the target: scans skip it.
TEST(Io, TemporaryFilesOfAtomicWritesAreRecognised) {
  EXPECT_TRUE(is_temporary_file("bank/walk.gen.tmp-motiongen-123"));
  EXPECT_TRUE(is_temporary_file("walk.gen.ckpt.tmp-motiongen-7"));
  EXPECT_FALSE(is_temporary_file("bank/walk.gen"));
  EXPECT_FALSE(is_temporary_file("bank/walk.tmp.gen"));
  EXPECT_FALSE(is_temporary_file("out.tmp-motiongen-1/walk.gen"));  // the name, not the folder
}

TEST(Io, ExtensionIsLowerCaseWithoutTheDot) {
  EXPECT_EQ(extension_of("a/b/01_01.AMC"), "amc");
  EXPECT_EQ(extension_of("walk.bvh"), "bvh");
  EXPECT_EQ(extension_of("archive.tar.gz"), "gz");
  EXPECT_EQ(extension_of("noext"), "");
  EXPECT_EQ(extension_of("dir.d/noext"), "");
  EXPECT_EQ(extension_of(".hidden"), "");
}

TEST(Io, ReplaceExtension) {
  EXPECT_EQ(replace_extension("a/b.bvh", "asf"), "a/b.asf");
  EXPECT_EQ(replace_extension("a/b", "amc"), "a/b.amc");
  EXPECT_EQ(replace_extension("a.b/c.d.e", "f"), "a.b/c.d.f");
}

}  // namespace
}  // namespace motiongen
