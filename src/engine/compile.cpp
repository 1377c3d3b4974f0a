#include "engine/model.h"

#include "engine/run_data.h"
#include "plants/plant_factory.h"
#include "scenario/symbols.h"

namespace hic::engine {
namespace {

// What only a run would meet (realised laws, commands, guards, the plant's sources, the
// joint controller's design), checked by building one Data; it names the trace's columns.
void compile_runs(Model& model) {
  model.laws = sim::realise_laws(model.spec());
  const Data probe(model);
  sim::record_plant(*probe.plant, model.plant);
  for (int i = 1; i <= model.plant.axes; ++i) {
    for (const char* base : {"x", "v", "a", "xm", "vm", "F", "Fm"}) {
      model.trace_columns.push_back(base + std::to_string(i));
    }
  }
  for (auto& extra : probe.extra_columns()) model.trace_columns.push_back(std::move(extra));
}

}  // namespace

std::shared_ptr<const Model> compile(std::shared_ptr<const scenario::Scenario> scenario) {
  auto model = std::make_shared<Model>();
  model->scenario = std::move(scenario);
  const scenario::Scenario& s = model->spec();
  placed_in(s, [&] { model->plant = sim::compile_plant(s); });
  model->symbols = scenario::measured_symbols(s);
  try {
    placed_in(s, [&] { compile_runs(*model); });
  } catch (const InputError& e) {
    model->refusal = e;
  }
  return model;
}

std::shared_ptr<const Model> compile(const scenario::Scenario& scenario) {
  return compile(std::make_shared<const scenario::Scenario>(scenario));
}

}  // namespace hic::engine
