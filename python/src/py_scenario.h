#pragma once
// hicsim.Scenario: a loaded, checked scenario. It keeps the JSON document it came from and the
// parameter overrides, so with_params() re-reads the document through the same strict loader
// (no second code path), and the engine's model, shared by every run.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "engine/model.h"
#include "scenario/scenario.h"

namespace hicsim {

struct PyScenario {
  nlohmann::json document;
  std::string label;  // the file, or what the text was called
  hic::scenario::ParameterMap overrides;
  std::shared_ptr<const hic::scenario::Scenario> model;
  std::shared_ptr<const hic::engine::Model> compiled;  // engine/model.h, compiled once
  std::string base_dir;  // absolute: the folder the document's relative paths (URDF) are in

  static PyScenario from_document(nlohmann::json document, std::string label,
                                  hic::scenario::ParameterMap overrides);
  // The document with its relative paths made absolute (so that it loads from anywhere).
  nlohmann::json portable_document() const;
};

void bind_scenario(pybind11::module_& m);

}  // namespace hicsim
