#include "python_interrupt.h"

namespace py = pybind11;

namespace hicsim {

PythonSignalCheck::PythonSignalCheck()
    : owner_(std::this_thread::get_id()), last_poll_(std::chrono::steady_clock::now()),
      installed_(this) {}

PythonSignalCheck::~PythonSignalCheck() { Py_XDECREF(exception_); }

bool PythonSignalCheck::stop_requested() {
  if (stopped_.load(std::memory_order_acquire)) return true;
  if (std::this_thread::get_id() != owner_) return false;  // a sweep's worker: the flag only
  const auto now = std::chrono::steady_clock::now();
  if (now - last_poll_ < kPollPeriod) return false;
  last_poll_ = now;
  const py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() == 0) return false;
  PyObject *type = nullptr, *value = nullptr, *traceback = nullptr;
  PyErr_Fetch(&type, &value, &traceback);
  PyErr_NormalizeException(&type, &value, &traceback);
  if (value != nullptr && traceback != nullptr) PyException_SetTraceback(value, traceback);
  Py_XDECREF(type);
  Py_XDECREF(traceback);
  exception_ = value;
  stopped_.store(true, std::memory_order_release);
  return true;
}

py::object PythonSignalCheck::exception() const {
  if (exception_ == nullptr) return py::none();
  return py::reinterpret_borrow<py::object>(exception_);
}

}  // namespace hicsim
