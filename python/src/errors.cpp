#include "errors.h"

#include <Python.h>

#include <exception>

#include "common/error.h"

namespace py = pybind11;

namespace hicsim {
namespace {

PyObject* input_error_type = nullptr;  // owned by the module (kept alive by m.attr)

void raise_input_error(const hic::InputError& e) {
  py::object error = py::reinterpret_borrow<py::object>(input_error_type)(e.what());
  const auto& where = e.where();
  error.attr("message") = e.message();
  error.attr("file") = where.file;
  error.attr("pointer") = where.pointer;
  error.attr("column") = where.column ? py::object(py::int_(*where.column)) : py::object(py::none());
  PyErr_SetObject(input_error_type, error.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  input_error_type = PyErr_NewExceptionWithDoc(
      "hicsim.InputError",
      "Invalid input: a scenario, parameter, impedance or trace that breaks a rule.\n\n"
      "Attributes: message (the rule broken), file (\"\" when not from a file), pointer (the\n"
      "JSON pointer of the bad value, RFC 6901, \"\" when none), column (1-based column in an\n"
      "expression, or None). str(error) is the CLI's message: 'file: pointer: column N: ...'.",
      PyExc_ValueError, nullptr);
  m.attr("InputError") = py::handle(input_error_type);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const hic::InputError& e) {
      raise_input_error(e);
    } catch (const hic::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
}

}  // namespace hicsim
