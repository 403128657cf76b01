// A two-bone ASF and AMC texts for it, for tests that need files on disk.
#pragma once

#include <string>

namespace motiongen::test {

// root (6 DOF) -> thigh (rx ry rz) -> shin (rx): 10 channels.
inline const char* small_asf() {
  return R"(:version 1.10
:name small
:units
  mass 1.0
  length 1
  angle deg
:root
   order TX TY TZ RX RY RZ
   axis XYZ
   position 0 0 0
   orientation 0 0 0
:bonedata
  begin
     id 1
     name thigh
     direction 0 -1 0
     length 2
     axis 0 0 0 XYZ
     dof rx ry rz
  end
  begin
     id 2
     name shin
     direction 0 -1 0
     length 3
     axis 0 0 0 XYZ
     dof rx
  end
:hierarchy
  begin
    root thigh
    thigh shin
  end
)";
}

// `frames` frames; frame f (1-based) has root tx = f + shift, every other value 0.
inline std::string small_amc(int frames, double shift = 0) {
  std::string s = ":FULLY-SPECIFIED\n:DEGREES\n";
  for (int f = 1; f <= frames; ++f)
    s += std::to_string(f) + "\nroot " + std::to_string(f + shift) + " 0 0 0 0 0\nthigh 0 0 0\nshin 0\n";
  return s;
}

}  // namespace motiongen::test
