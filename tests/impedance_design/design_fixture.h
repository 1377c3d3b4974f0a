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

// Hogan's Zm = M s + B + K/s against the four corners of a sliding mass with friction
// (scenarios/designs/position_resistive_mass_damping_stiffness.json, coarser): M free too.
inline nlohmann::json position_design_three() {
  return nlohmann::json::parse(R"({
    "name": "t_position3",
    "scenario": "fig5_resistive_position.json",
    "stage": "move",
    "environment": {"parameters": [{"name": "Me", "linspace": [0.5, 5, 2]},
                                   {"name": "Be", "linspace": [1, 50, 2]}]},
    "free": [{"name": "B", "linspace": [2, 400, 20]}, {"name": "K", "logspace": [10, 20000, 20]},
             {"name": "M", "logspace": [0.2, 5]}],
    "constraints": {"spectral_radius_margin": 0.0005, "max_overshoot_percent": 20,
                    "max_settling_time": 2.5, "max_peak_force": 15},
    "objective": {"minimize": "settling_time"},
    "step": 0.1,
    "verify": {"simulate": false}
  })");
}

inline DesignSpec parse(const nlohmann::json& doc) {
  return parse_design(doc, "design.json", std::string(HIC_SOURCE_DIR) + "/scenarios");
}

}  // namespace hic::impedance_design::testing
