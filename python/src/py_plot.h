#pragma once
// The CLI's figures (analysis/plot_figures.h) as data for hicsim's matplotlib renderer
// (hicsim.plot_trace, RunResult.plot, hicsim.plot_bode): the same panels, labels, stage
// markers and colours as `hic-sim plot`.
#include <pybind11/pybind11.h>

namespace hicsim {

void bind_plot(pybind11::module_& m);

}  // namespace hicsim
