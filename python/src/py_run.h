#pragma once
// hicsim._core.run: one run of a scenario into memory, the GIL released while it integrates.
#include <pybind11/pybind11.h>

namespace hicsim {

void bind_run(pybind11::module_& m);

}  // namespace hicsim
