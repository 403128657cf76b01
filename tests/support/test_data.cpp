#include "support/test_data.h"

#include <cstdlib>
#include <filesystem>

#include "motiongen/mocap/io.h"

namespace motiongen::test {

std::string data_dir() {
  if (const char* env = std::getenv("MOTIONGEN_DATA_DIR"); env && *env) return env;
  return MOTIONGEN_DATA_DIR;
}

std::string data_path(const std::string& relative) { return data_dir() + "/" + relative; }

bool have_data() { return std::filesystem::exists(data_path("MANIFEST.tsv")); }

const Manifest& manifest() {
  static const Manifest m = load_manifest(data_path("MANIFEST.tsv"));
  return m;
}

std::vector<const ManifestRow*> rows_with_extension(const std::string& ext) {
  std::vector<const ManifestRow*> out;
  for (const ManifestRow& r : manifest().rows)
    if (extension_of(r.path) == ext) out.push_back(&r);
  return out;
}

}  // namespace motiongen::test
