#pragma once
// Design files for the tests, written inline over the shipped scenarios.
#include <string>

#include <nlohmann/json.hpp>

#include "impedance_design/design_loader.h"

namespace hic::impedance_design::testing {

inline nlohmann::json force_design() {
  return nlohmann::json::parse(R"({
    "name": "t_force",
    "scenario": "fig2_capacitive.json",
    "stage": "press",
    "environment": {"parameters": [{"name": "k", "logspace": [500, 50000, 3]}], "sampling": "grid"},
    "free": [{"name": "B", "linspace": [5, 400, 24]}, {"name": "M", "logspace": [0.05, 20, 24]}],
    "constraints": {"spectral_radius_margin": 0.0005},
    "step": 10
  })");
}

inline DesignSpec parse(const nlohmann::json& doc) {
  return parse_design(doc, "design.json", std::string(HIC_SOURCE_DIR) + "/scenarios");
}

}  // namespace hic::impedance_design::testing
