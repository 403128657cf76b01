// A clip as a numeric array for other tools: its channels, joint positions
// or joint rotations, and the writers for NumPy's .npy format (version 1.0,
// little-endian, C order, written directly) and CSV.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "motiongen/mocap/clip.h"
#include "motiongen/mocap/rotations.h"

namespace motiongen {

enum class ArrayContent { channels, positions, rotations };
ArrayContent array_content_from_name(const std::string& name);  // channels | positions | rotations; throws Error
std::string array_content_name(ArrayContent what);

struct ArraySettings {
  ArrayContent what = ArrayContent::positions;
  RotationForm rotation = RotationForm::quat;  // with rotations
  RotationSpace space = RotationSpace::local;  // with rotations
};

struct ClipArray {
  // channels: frames x channels; positions: frames x points x 3; rotations:
  // frames x bones x 4 | 3 x 3 | 3 | 6 (rotations.h).
  std::vector<std::size_t> shape;
  std::vector<double> values;  // row-major
  // Per frame, one name per value of a row: "lfemur.rx", "lfemur.x",
  // "lfemur.qw", "lfemur.m01", ...: the CSV header.
  std::vector<std::string> columns;
  std::vector<std::string> names;  // the second axis: channels, points or bones
  std::vector<int> parents;        // positions and rotations: parent of each point / bone (-1: root)
};

ClipArray clip_array(const Clip& clip, const ArraySettings& settings);

// .npy bytes of the array as float32 (`float64` false) or float64.
std::string npy_bytes(const ClipArray& array, bool float64 = false);
// CSV: the columns as a header, then one row per frame (%.9g, or %.17g for float64).
std::string csv_text(const ClipArray& array, bool float64 = false);

}  // namespace motiongen
