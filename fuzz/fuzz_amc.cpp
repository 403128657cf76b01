// libFuzzer target: AMC parser against a fixed small skeleton. Any input must
// parse or throw motiongen::Error; parsed clips round-trip exactly.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"

namespace {
const char* kAsf = R"(:version 1.10
:name fuzz
:units
  mass 1.0
  length 0.45
  angle deg
:root
   order TX TY TZ RX RY RZ
   axis XYZ
   position 0 0 0
   orientation 0 0 0
:bonedata
  begin
     id 1
     name lhipjoint
     direction 0.67 -0.71 0.18
     length 2.6
     axis 0 0 0 XYZ
  end
  begin
     id 2
     name lfemur
     direction 0.34 -0.94 0
     length 7.4
     axis 0 0 20 XYZ
     dof rx ry rz
  end
  begin
     id 3
     name ltibia
     direction 0.34 -0.94 0
     length 7.9
     axis 0 0 20 XYZ
     dof rx
  end
:hierarchy
  begin
    root lhipjoint
    lhipjoint lfemur
    lfemur ltibia
  end
)";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto sk = motiongen::parse_asf(kAsf);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  motiongen::Clip clip;
  try {
    clip = motiongen::parse_amc(text, sk);
  } catch (const motiongen::Error&) {
    return 0;
  }
  const motiongen::Clip again = motiongen::parse_amc(motiongen::write_amc(clip), sk);
  if (again.data() != clip.data()) std::abort();
  return 0;
}
