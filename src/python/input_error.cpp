#include "input_error.h"

#include <stdexcept>

namespace py = pybind11;

namespace apfield::python {
namespace {

/// The InputError class, created once with the module and kept for as long as the process runs.
PyObject* input_error_type = nullptr;

[[noreturn]] void raise_input_error(const Error& error) {
  const py::object exception = py::handle(input_error_type)(to_string(error));
  const bool located = error.location.has_value();
  exception.attr("file") = located ? py::object(py::str(error.location->file)) : py::none();
  exception.attr("line") = located ? error.location->line : 0;
  exception.attr("column") = located ? error.location->column : 0;
  exception.attr("message") = error.message;
  PyErr_SetObject(input_error_type, exception.ptr());
  throw py::error_already_set();
}

[[noreturn]] void raise_interrupt() {
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

}  // namespace

void add_input_error(py::module_& module) {
  py::dict defaults;
  defaults["file"] = py::none();
  defaults["line"] = 0;
  defaults["column"] = 0;
  defaults["message"] = "";
  input_error_type = PyErr_NewExceptionWithDoc(
      "apfield.InputError",
      "A scenario, option or file apfield cannot use. str(error) is what the command line prints "
      "(FILE:LINE:COLUMN: message); .file is the file as named (\"<string>\" for YAML text, None "
      "when the error is about no file), .line and .column are 1-based (0 when unknown), "
      ".message says what is wrong and what is allowed.",
      PyExc_ValueError, defaults.ptr());
  if (input_error_type == nullptr) throw py::error_already_set();
  module.add_object("InputError", py::handle(input_error_type));
}

void raise_error(const Error& error) {
  switch (error.kind) {
    case ErrorKind::bad_input:
      raise_input_error(error);
    case ErrorKind::interrupted:
      raise_interrupt();
    case ErrorKind::runtime_failure:
      break;
  }
  throw std::runtime_error(to_string(error));
}

}  // namespace apfield::python
