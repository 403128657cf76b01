// libFuzzer target: generator model files, read without torch. Any input must
// parse or throw motiongen::Error (one line, naming the file); a parsed file
// must write and parse again identically.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_support.h"
#include "generator/model_file.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace motiongen::generator;
  const std::string bytes = with_header_fixed(data, size);
  ModelFile f;
  try {
    f = parse_model_file(bytes, "fuzz.gen");
  } catch (const motiongen::Error& e) {
    if (!one_line_naming(e, "fuzz.gen")) std::abort();
    return 0;
  }
  const std::string path = "/tmp/fuzz_generator_model." + std::to_string(getpid()) + ".gen";
  write_model_file(path, f);
  const ModelFile again = read_model_file(path);  // must not throw
  std::remove(path.c_str());
  if (again.tensors.size() != f.tensors.size()) std::abort();
  for (std::size_t i = 0; i < f.tensors.size(); ++i)
    if (again.tensors[i].data != f.tensors[i].data || again.tensors[i].shape != f.tensors[i].shape) std::abort();
  return 0;
}
