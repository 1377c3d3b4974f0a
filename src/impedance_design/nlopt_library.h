#pragma once
// NLopt's C API, loaded by dlopen when `design` first optimises instead of by the dynamic loader
// at every start: only the optimiser uses it, and linking it cost every command 0.7 ms of
// start-up (a hello-world process 0.95 -> 1.68 ms; docs/performance.md).
#include <nlopt.h>

namespace hic::impedance_design {

struct NloptLibrary {
  decltype(&nlopt_create) create;
  decltype(&nlopt_destroy) destroy;
  decltype(&nlopt_set_lower_bounds) set_lower_bounds;
  decltype(&nlopt_set_upper_bounds) set_upper_bounds;
  decltype(&nlopt_set_min_objective) set_min_objective;
  decltype(&nlopt_set_maxeval) set_maxeval;
  decltype(&nlopt_set_xtol_rel) set_xtol_rel;
  decltype(&nlopt_set_initial_step1) set_initial_step1;
  decltype(&nlopt_optimize) optimize;
  decltype(&nlopt_force_stop) force_stop;
};

// The library, loaded once (thread-safe). Throws IoError (exit 3) naming the library and the
// loader's reason when it is not installed (Debian: libnlopt0).
const NloptLibrary& nlopt_library();

// Loads the library of that soname: what nlopt_library() does with libnlopt.so.0.
NloptLibrary load_nlopt(const char* soname);

}  // namespace hic::impedance_design
