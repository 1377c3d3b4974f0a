#pragma once
// hicsim.InputError (a ValueError carrying file, pointer, column and message of
// hic::InputError) and the translation of hic-sim's exceptions into Python ones.
#include <pybind11/pybind11.h>

namespace hicsim {

void bind_errors(pybind11::module_& m);

}  // namespace hicsim
