#include "motiongen/mocap/error.h"

#include "bindings.h"

namespace motiongen::python {

void register_errors(py::object error_type) {
  // Kept alive for the process (translators outlive module objects).
  static py::object* type = nullptr;
  if (!type) type = new py::object(std::move(error_type));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      py::object exc = (*type)(e.what());
      exc.attr("reason") = e.reason();
      exc.attr("file") = e.file().empty() ? py::object(py::none()) : py::object(py::str(e.file()));
      exc.attr("line") = e.line() ? py::object(py::int_(e.line())) : py::object(py::none());
      exc.attr("column") = e.column() ? py::object(py::int_(e.column())) : py::object(py::none());
      PyErr_SetObject(type->ptr(), exc.ptr());
    }
  });
}

}  // namespace motiongen::python
