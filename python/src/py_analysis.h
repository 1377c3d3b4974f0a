#pragma once
// hicsim._core: check_duality, analyze, diff and the Trace they compare. Each returns the
// library's JSON report as Python objects (the same fields as the CLI's --json), plus arrays
// where a report has curves.
#include <pybind11/pybind11.h>

namespace hicsim {

void bind_analysis(pybind11::module_& m);

}  // namespace hicsim
