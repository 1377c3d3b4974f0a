#include "sweep/expansion.h"

#include "common/error.h"
#include "expr/expression.h"

namespace hic::sweep {

Expansion::Expansion(const SweepSpec& spec, std::vector<scenario::ParameterMap> base_parameters)
    : spec_(&spec), base_(std::move(base_parameters)), draws_(spec.random) {
  for (const auto& g : spec.grid) names_.push_back(g.name);
  for (const auto& r : spec.random.parameters) names_.push_back(r.name);
  for (const auto& d : spec.derived) names_.push_back(d.name);
  if (!spec.grid.empty()) {
    if (spec.combine == SweepSpec::Combine::Zip) {
      grid_points_ = static_cast<std::int64_t>(spec.grid.front().values.size());
    } else {
      for (const auto& g : spec.grid) grid_points_ *= static_cast<std::int64_t>(g.values.size());
    }
  }
  const std::int64_t samples = spec.random.parameters.empty() ? 1 : spec.random.samples;
  size_ = static_cast<std::int64_t>(spec.scenarios.size()) * grid_points_ * samples;
}

Variant Expansion::variant(std::int64_t index) const {
  const std::int64_t samples = spec_->random.parameters.empty() ? 1 : spec_->random.samples;
  Variant v;
  v.index = index;
  const std::int64_t sample = index % samples;
  std::int64_t point = (index / samples) % grid_points_;
  v.scenario = static_cast<std::size_t>(index / samples / grid_points_);
  // Grid values: mixed-radix digits of the point, the last parameter fastest.
  std::vector<double> grid(spec_->grid.size());
  for (std::size_t k = spec_->grid.size(); k-- > 0;) {
    const auto& values = spec_->grid[k].values;
    if (spec_->combine == SweepSpec::Combine::Zip) {
      grid[k] = values[static_cast<std::size_t>(point)];
    } else {
      const auto n = static_cast<std::int64_t>(values.size());
      grid[k] = values[static_cast<std::size_t>(point % n)];
      point /= n;
    }
  }
  v.values = grid;
  for (std::size_t p = 0; p < spec_->random.parameters.size(); ++p)
    v.values.push_back(draws_.value(p, sample));
  if (spec_->derived.empty()) return v;

  // Derived values read the base scenario's parameters, the swept ones and other derived ones
  // (evaluated in dependency order, like the scenario's own expression parameters).
  expr::SymbolTable symbols;
  for (const auto& [name, value] : base_[v.scenario]) symbols.define(name, value);
  for (std::size_t k = 0; k < v.values.size(); ++k) symbols.define(names_[k], v.values[k]);
  const std::size_t first = v.values.size();
  v.values.resize(names_.size());
  std::vector<bool> done(spec_->derived.size(), false);
  std::vector<std::string> pending;
  for (const auto& d : spec_->derived) pending.push_back(d.name);
  // A derived name shadows the base value it overrides: it is unknown until evaluated.
  std::size_t left = spec_->derived.size();
  while (left > 0) {
    bool progress = false;
    for (std::size_t k = 0; k < spec_->derived.size(); ++k) {
      if (done[k]) continue;
      const auto& d = spec_->derived[k];
      expr::SymbolTable visible;
      for (const auto& name : symbols.names()) {
        bool pending_name = false;
        for (std::size_t j = 0; j < spec_->derived.size(); ++j)
          pending_name = pending_name || (!done[j] && spec_->derived[j].name == name);
        if (!pending_name) visible.define(name, *symbols.find(name));
      }
      try {
        const expr::Expression e(d.expression, visible);
        const double value = e.evaluate();
        v.values[first + k] = value;
        symbols.define(d.name, value);
        done[k] = true;
        --left;
        progress = true;
      } catch (const InputError&) {
        // Not yet: it reads a derived value still pending (or is wrong; reported below).
      }
    }
    if (!progress) {
      for (std::size_t k = 0; k < spec_->derived.size(); ++k) {
        if (done[k]) continue;
        const auto& d = spec_->derived[k];
        expr::SymbolTable all;
        for (const auto& name : symbols.names()) all.define(name, *symbols.find(name));
        try {
          const expr::Expression e(d.expression, all);
        } catch (const InputError& error) {
          throw error.within(spec_->file, d.pointer);
        }
        throw InputError("derived parameter '" + d.name + "' depends on itself",
                         {spec_->file, d.pointer, std::nullopt});
      }
    }
  }
  return v;
}

scenario::ParameterMap Expansion::overrides(const Variant& v) const {
  scenario::ParameterMap out;
  for (std::size_t k = 0; k < names_.size(); ++k) out[names_[k]] = v.values[k];
  return out;
}

}  // namespace hic::sweep
