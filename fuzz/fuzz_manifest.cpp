// libFuzzer target: MANIFEST.tsv. Any input must parse or throw
// motiongen::Error (one line, naming the file).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_support.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const motiongen::Manifest m = motiongen::parse_manifest(text, "data/MANIFEST.tsv");
    for (const auto& r : m.rows)
      if (r.path.empty() || m.find(r.path) == nullptr) std::abort();
  } catch (const motiongen::Error& e) {
    if (!one_line_naming(e, "data/MANIFEST.tsv")) std::abort();
  }
  return 0;
}
