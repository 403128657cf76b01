// Shared by the Python package's two extension modules: `_core` (formats,
// clips, kinematics, the discriminator; no libtorch) and `_generator` (the
// generator, banks, repair and the pipeline; loads libtorch), which Python
// imports only when a generator is first used.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "motiongen/mocap/clip.h"

namespace motiongen::python {

namespace py = pybind11;

// A clip as Python holds it: the motion and the file it came from ("" when
// made in memory), for messages.
struct PyClip {
  Clip clip;
  std::string path;
};
using ClipPtr = std::shared_ptr<PyClip>;

inline ClipPtr make_clip(Clip clip, std::string path = {}) {
  return std::make_shared<PyClip>(PyClip{std::move(clip), std::move(path)});
}

// motiongen::Error -> motiongen.Error (a ValueError with .reason, .file,
// .line, .column); `error_type` is the Python class.
void register_errors(py::object error_type);

void bind_clip(py::module_& m);
void bind_discriminator(py::module_& m);

}  // namespace motiongen::python
