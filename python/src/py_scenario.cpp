#include "py_scenario.h"

#include <utility>

#include <pybind11/stl.h>

#include "engine/simulation.h"
#include "io/json_document.h"
#include "io/scenario_loader.h"
#include "json_to_python.h"

namespace py = pybind11;
using hic::scenario::ParameterMap;

namespace hicsim {

PyScenario PyScenario::from_document(nlohmann::json document, std::string label,
                                     ParameterMap overrides) {
  auto model = std::make_shared<const hic::scenario::Scenario>(
      hic::io::parse_scenario(document, label, overrides));
  // As `hic-sim validate`: a design that cannot be simulated (improper impedance, Zm not
  // realisable) is refused when loaded, not at the first run.
  auto compiled = hic::engine::compile(model);
  const hic::sim::Simulation check(compiled);
  return {std::move(document), std::move(label), std::move(overrides), std::move(model),
          std::move(compiled)};
}

namespace {

PyScenario load(const std::string& path, const ParameterMap& params) {
  return PyScenario::from_document(hic::io::read_json_file(path), path, params);
}

PyScenario from_json(const std::string& text, const std::string& label,
                     const ParameterMap& params) {
  return PyScenario::from_document(hic::io::parse_json_text(text, label), label, params);
}

// A dict from Python goes through JSON text, so it meets exactly the file's rules.
PyScenario from_dict(const py::dict& document, const std::string& label,
                     const ParameterMap& params) {
  const auto text = py::module_::import("json").attr("dumps")(document).cast<std::string>();
  return from_json(text, label, params);
}

// Overrides on top of the ones already applied (a dict, keywords, or both); the loader
// checks every name.
PyScenario with_params(const PyScenario& s, const py::args& args, const py::kwargs& kwargs) {
  ParameterMap merged = s.overrides;
  for (const auto& arg : args) {
    for (const auto& [name, value] : arg.cast<std::map<std::string, double>>()) merged[name] = value;
  }
  for (const auto& [name, value] : kwargs) merged[name.cast<std::string>()] = value.cast<double>();
  return PyScenario::from_document(s.document, s.label, std::move(merged));
}

// The document with the overridden parameters written in, so that
// Scenario.from_dict(s.to_dict()) is the same scenario.
py::object to_dict(const PyScenario& s) {
  nlohmann::json document = s.document;
  for (const auto& [name, value] : s.overrides) document["parameters"][name] = value;
  return to_python(document);
}

std::vector<std::string> stage_names(const PyScenario& s) {
  std::vector<std::string> names;
  for (const auto& stage : s.model->stages) names.push_back(stage.name);
  return names;
}

std::vector<std::string> trace_columns(const PyScenario& s) {
  std::vector<std::string> columns{"t", "stage"};
  for (const auto& c : s.compiled->trace_columns) columns.push_back(c);
  return columns;
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<PyScenario>(m, "Scenario",
                         "A scenario (docs/scenario-format.md), read and checked by the same "
                         "strict loader as the hic-sim CLI. Immutable: with_params() returns a "
                         "new one.")
      .def_static("load", &load, py::arg("path"), py::arg("params") = ParameterMap{},
                  "Scenario.load(path, params={}) -> Scenario\n\n"
                  "Reads, validates and converts the scenario file at `path`; `params` override "
                  "the file's parameters. Raises hicsim.InputError naming the file and the JSON "
                  "pointer of the bad value.")
      .def_static("from_json", &from_json, py::arg("text"), py::arg("label") = "<string>",
                  py::arg("params") = ParameterMap{},
                  "Scenario.from_json(text, label='<string>', params={}) -> Scenario\n\n"
                  "The same from JSON text; `label` names it in error messages.")
      .def_static("from_dict", &from_dict, py::arg("document"), py::arg("label") = "<dict>",
                  py::arg("params") = ParameterMap{},
                  "Scenario.from_dict(document, label='<dict>', params={}) -> Scenario\n\n"
                  "The same from a dict shaped like the JSON file (e.g. another scenario's "
                  "to_dict()).")
      .def("with_params", &with_params,
           "with_params(params={}, **NAME=VALUE) -> Scenario\n\n"
           "A copy with parameters overridden, e.g. s.with_params(Kp=900, Bp=60); every name "
           "must be one of the scenario's parameters (hicsim.InputError otherwise).")
      .def("to_dict", &to_dict,
           "The scenario document as a dict, overridden parameters written in.")
      .def("trace_columns", &trace_columns,
           "The trace's column names: t, stage and the plant's columns "
           "(docs/trace-format.md).")
      .def_property_readonly("name", [](const PyScenario& s) { return s.model->name; })
      .def_property_readonly("description",
                             [](const PyScenario& s) { return s.model->description; })
      .def_property_readonly("file", [](const PyScenario& s) { return s.model->file; })
      .def_property_readonly("parameters",
                             [](const PyScenario& s) {
                               return std::map<std::string, double>(s.model->parameters.begin(),
                                                                    s.model->parameters.end());
                             },
                             "Every parameter's value after overrides and expressions.")
      .def_property_readonly("overrides",
                             [](const PyScenario& s) {
                               return std::map<std::string, double>(s.overrides.begin(),
                                                                    s.overrides.end());
                             })
      .def_property_readonly("duration", [](const PyScenario& s) { return s.model->duration; },
                             "End time, s.")
      .def_property_readonly("sample_rate",
                             [](const PyScenario& s) { return s.model->controller.sample_rate; },
                             "Controller rate, Hz.")
      .def_property_readonly("every", [](const PyScenario& s) { return s.model->output.every; },
                             "Trace rows per controller samples (output.every).")
      .def_property_readonly("axes", [](const PyScenario& s) { return s.model->axes(); })
      .def_property_readonly("stages", &stage_names, "Stage names, in file order.")
      .def("__repr__", [](const PyScenario& s) {
        return "<hicsim.Scenario '" + s.model->name + "' from " +
               (s.label.empty() ? std::string("<string>") : s.label) + ">";
      });
}

}  // namespace hicsim
