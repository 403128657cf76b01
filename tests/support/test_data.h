// Access to the shared real data (../shared/mocap) for tests.
#pragma once

#include <string>
#include <vector>

#include "motiongen/mocap/manifest.h"

namespace motiongen::test {

// Folder holding MANIFEST.tsv (compiled in; MOTIONGEN_DATA_DIR overrides).
std::string data_dir();
std::string data_path(const std::string& relative);
const Manifest& manifest();  // loaded once
// Whether the shared data is there (MANIFEST.tsv in data_dir()).
bool have_data();
// Rows whose path ends in `.ext`.
std::vector<const ManifestRow*> rows_with_extension(const std::string& ext);

}  // namespace motiongen::test

// First statement of every test that reads the shared data: without it the
// test is reported as skipped, with the reason, instead of failing.
#define MOTIONGEN_REQUIRE_DATA()                                                                          \
  do {                                                                                                    \
    if (!::motiongen::test::have_data())                                                                  \
      GTEST_SKIP() << "needs the shared mocap data (no MANIFEST.tsv in " << ::motiongen::test::data_dir() \
                   << "; set MOTIONGEN_DATA_DIR)";                                                        \
  } while (false)
