#pragma once
// The base scenario's document with a design filled in (docs/design.md, "Outputs"): the free
// parameters' values, the design's controller rate and loop delay and, for a verification run,
// one environment of the range (its parameters, or its impedance as the port's Ze) without the
// port environment's sources v_e, F_e.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "impedance_design/design_spec.h"
#include "impedance_design/environment_cases.h"

namespace hic::impedance_design {

// `environment` null: the base scenario's own environment. Throws InputError when a listed
// impedance is to be simulated on a plant that is not a one-DOF port.
nlohmann::json design_scenario_document(const DesignSpec& spec, const std::vector<double>& values,
                                        const EnvironmentCase* environment = nullptr);

// Writes `text` to `path` under a temporary name, then renames it (nothing half-written).
// Throws IoError when the machine refuses.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace hic::impedance_design
