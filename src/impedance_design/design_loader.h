#pragma once
// Reading a design file (docs/design.md, schemas/design.schema.json) as strictly as a scenario:
// unknown keys with "did you mean", wrong types and ranges, each error a hic::InputError naming
// the file and the JSON pointer. The base scenario is read and loaded once here; the stage, the
// axis and every named parameter are checked against it.
#include <string>

#include <nlohmann/json.hpp>

#include "impedance_design/design_spec.h"

namespace hic::impedance_design {

DesignSpec load_design(const std::string& path);
// The same for a parsed document; a relative scenario path is resolved against `base_dir`.
DesignSpec parse_design(const nlohmann::json& document, const std::string& file_label,
                        const std::string& base_dir);

// Largest number of candidates (free-parameter grid points) and of environments.
inline constexpr int kMaxGridPoints = 2000;    // per free parameter
inline constexpr int kMaxEnvironments = 1000;
// Free parameters of one design, and the optimiser's evaluation budget: DIRECT-L's cost grows
// fast with the dimension, and 10^5 evaluations is minutes for a many-environment range.
inline constexpr int kMaxFreeParameters = 8;
inline constexpr int kMaxEvaluations = 100'000;

}  // namespace hic::impedance_design
