// libFuzzer target: ASF parser. Any input must either parse or throw
// motiongen::Error; a parsed skeleton must write and parse again identically.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::shared_ptr<const motiongen::Skeleton> sk;
  try {
    sk = motiongen::parse_asf(text);
  } catch (const motiongen::Error&) {
    return 0;
  }
  const auto again = motiongen::parse_asf(motiongen::write_asf(*sk));  // must not throw
  if (again->channel_names() != sk->channel_names()) std::abort();
  return 0;
}
