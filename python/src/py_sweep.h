#pragma once
// hicsim._core.sweep: a parameter study (docs/sweep.md) through the sweep library, the GIL
// released while it runs, Ctrl-C polled as in a run.
#include <pybind11/pybind11.h>

namespace hicsim {

void bind_sweep(pybind11::module_& m);

}  // namespace hicsim
