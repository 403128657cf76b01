// motiongen._core: everything but the generator (no libtorch).
#include "bindings.h"
#include "motiongen/mocap/error.h"
#include "motiongen/scene/scene.h"
#include "motiongen_version.h"

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace motiongen::python;
  m.doc() = "motiongen's compiled core: formats, clips, kinematics and the discriminator";
  m.attr("__version__") = MOTIONGEN_VERSION;
  py::exception<motiongen::Error> error(m, "Error", PyExc_ValueError);
  register_errors(error);
  motiongen::scene::register_scene_readers();  // load() reads FBX and glTF too
  bind_clip(m);
  bind_discriminator(m);
}
