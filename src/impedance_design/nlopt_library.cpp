#include "impedance_design/nlopt_library.h"

#include <dlfcn.h>

#include <string>

#include "common/error.h"

namespace hic::impedance_design {
namespace {

constexpr const char* kLibrary = "libnlopt.so.0";  // the soname the Debian package libnlopt0 ships

[[noreturn]] void refuse(const char* soname, const std::string& what) {
  throw IoError("cannot load NLopt (" + std::string(soname) + ", Debian package libnlopt0), " +
                "which `design` uses to optimise: " + what);
}

template <typename F>
void bind_symbol(void* handle, const char* soname, const char* name, F& out) {
  void* symbol = ::dlsym(handle, name);
  if (!symbol) refuse(soname, std::string("no symbol ") + name);
  out = reinterpret_cast<F>(symbol);
}

}  // namespace

NloptLibrary load_nlopt(const char* soname) {
  void* handle = ::dlopen(soname, RTLD_NOW | RTLD_LOCAL);  // kept open for the process
  if (!handle) refuse(soname, ::dlerror());
  const auto bind = [&](const char* name, auto& out) { bind_symbol(handle, soname, name, out); };
  NloptLibrary lib{};
  bind("nlopt_create", lib.create);
  bind("nlopt_destroy", lib.destroy);
  bind("nlopt_set_lower_bounds", lib.set_lower_bounds);
  bind("nlopt_set_upper_bounds", lib.set_upper_bounds);
  bind("nlopt_set_min_objective", lib.set_min_objective);
  bind("nlopt_set_maxeval", lib.set_maxeval);
  bind("nlopt_set_xtol_rel", lib.set_xtol_rel);
  bind("nlopt_set_initial_step1", lib.set_initial_step1);
  bind("nlopt_optimize", lib.optimize);
  bind("nlopt_force_stop", lib.force_stop);
  return lib;
}

const NloptLibrary& nlopt_library() {
  static const NloptLibrary lib = load_nlopt(kLibrary);  // a throw leaves it to the next call
  return lib;
}

}  // namespace hic::impedance_design
