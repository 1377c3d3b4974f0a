#pragma once
// The variants of a sweep, by index, computed on demand (nothing is stored per variant):
// index = (scenario * G + grid point) * R + random sample, with G grid points (product: the
// last parameter, in alphabetical order, varies fastest; zip: the k-th value of each) and R
// random samples. Random draws depend on (seed, sample) only, so every scenario and grid
// point sees the same draws (common random numbers) and the rows do not depend on -j.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "expr/symbol_table.h"
#include "scenario/scenario.h"
#include "sweep/random_draws.h"
#include "sweep/sweep_spec.h"

namespace hic::sweep {

struct Variant {
  std::int64_t index = 0;
  std::size_t scenario = 0;  // into SweepSpec::scenarios
  // Swept, random, then derived values, in the order of Expansion::parameter_names().
  std::vector<double> values;
};

class Expansion {
 public:
  // Throws InputError when a derived parameter depends on itself (through others).
  // `base_parameters[k]` are the parameters of scenarios[k] as loaded without overrides: the
  // values derived expressions may read besides the swept ones.
  Expansion(const SweepSpec& spec, std::vector<scenario::ParameterMap> base_parameters);

  std::int64_t size() const { return size_; }
  const std::vector<std::string>& parameter_names() const { return names_; }
  // Throws InputError (at the derived parameter's pointer) when an expression cannot be
  // evaluated; evaluates to NaN or inf are values, refused later by the scenario loader.
  Variant variant(std::int64_t index) const;
  // The overrides for the scenario loader.
  scenario::ParameterMap overrides(const Variant& v) const;

 private:
  const SweepSpec* spec_;
  std::vector<scenario::ParameterMap> base_;
  RandomDraws draws_;
  std::vector<std::string> names_;
  std::int64_t grid_points_ = 1;
  std::int64_t size_ = 0;
  std::vector<std::size_t> derived_order_;  // indices into spec.derived, dependencies first

  // Throws InputError at a derived parameter that depends on itself.
  void order_derived();
};

}  // namespace hic::sweep
