// libFuzzer target: discriminator model files (container and CBOR payload).
// Any input must load or throw motiongen::Error (one line, naming the file);
// a loaded model (but a version-1 one) must save and load again.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_support.h"
#include "motiongen/discriminator/model_io.h"
#include "motiongen/mocap/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes = with_header_fixed(data, size);
  motiongen::discriminator::Model m;
  try {
    m = motiongen::discriminator::load_from_bytes(bytes, "fuzz.disc");
  } catch (const motiongen::Error& e) {
    if (!one_line_naming(e, "fuzz.disc")) std::abort();
    return 0;
  }
  if (m.legacy_rule) return 0;  // version-1 models are read, not written
  const std::string path = "/tmp/fuzz_discriminator_model." + std::to_string(getpid()) + ".disc";
  motiongen::discriminator::save(m, path);
  const auto again = motiongen::discriminator::load(path);  // must not throw
  std::remove(path.c_str());
  if (again.templates != m.templates || again.styles != m.styles) std::abort();
  return 0;
}
