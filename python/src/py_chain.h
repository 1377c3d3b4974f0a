#pragma once
// hicsim.Chain: forward kinematics, Jacobian, mass matrix and gravity of a serial_chain
// scenario's arm at a joint position (docs/python.md, "Arms").
#include <pybind11/pybind11.h>

namespace hicsim {

void bind_chain(pybind11::module_& m);

}  // namespace hicsim
